#pragma once
// The descriptor cache's secret: 32 random bytes in "<folder>/secret", made
// with the folder, readable and writable by its owner only (mode 0600), the
// key of the HMAC-SHA-256 that ends every entry (descriptor_cache.cpp). A
// writer who cannot read it cannot make an entry the cache believes.

#include <array>
#include <optional>
#include <string>

namespace isc::detail {

constexpr std::size_t kCacheSecretBytes = 32;
using CacheSecret = std::array<unsigned char, kCacheSecretBytes>;

/// "<folder>/secret".
std::string cache_secret_path(const std::string& folder);

/// The folder's secret, or nullopt when it has none (yet). Throws IoError
/// naming the secret's path, on one line that says to remove it, when the
/// file is no sound secret of this user's: a link, not a regular file, not
/// 32 bytes, readable or writable by group or others, owned by another
/// user, or unreadable.
std::optional<CacheSecret> read_cache_secret(const std::string& folder);

/// The folder's secret, made first when it has none: random bytes
/// (getrandom) written to a temporary of mode 0600 and linked into place
/// without replacing, so that processes creating it at once all end up
/// with the one that was linked first. The folder must exist. Throws
/// IoError (naming the folder) when the secret cannot be made, and what
/// read_cache_secret throws.
CacheSecret make_cache_secret(const std::string& folder);

}  // namespace isc::detail
