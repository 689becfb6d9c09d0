// The precompiled headers' own target (isc_pch, src/CMakeLists.txt) needs a
// source; the library's parts reuse its headers.
