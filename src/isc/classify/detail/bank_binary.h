#pragma once
// The binary template bank format (template_bank.h, BankFormat::Binary).
//
// File (native byte order; the byte-order mark makes a file from a machine
// of the other order an error, not garbage):
//   "isc-bank-b3\n"                       12 bytes (kBinaryBankMagic)
//   uint32 0x01020304                     byte-order mark
//   uint64 payload size                   at most kMaxStorageBytes, and at
//                                         most 1032 times the stream's size
//   uint64 FNV-1a of the payload
//   zlib stream of the payload            to the end of the file
// Payload:
//   uint32 length, then that many bytes   a YAML header: vertices, every
//                                         descriptor option (as in the YAML
//                                         bank), mode, normalization,
//                                         classes, points
//   uint32 count, then count templates    int32 label, uint32 length + source,
//                                         matrix
//   uint32 count, then count point sets   int32 label, source, matrix, then
//                                         the global descriptor: int32
//                                         count + floats (Shape-DNA), int32
//                                         count + floats (shell harmonics);
//                                         both empty for none
//   uint8 has scales                      1: count × kFusedChannels doubles
//                                         (point-set order), then double
//                                         unknown_above
// Matrix: int32 rows, int32 cols, then per column an int32: −1 when its
// values follow, else the index of an earlier column it equals bit for bit
// (|DFT| columns over the angle repeat: with 4 bins the third harmonic is
// the first's); then the stored columns' floats, column after column, as
// four byte planes (every value's first byte, then every second byte, ...),
// which zlib compresses better than whole floats. Everything is lossless:
// a bank reads back bit for bit.

#include <cstddef>
#include <string>

#include "isc/classify/template_bank.h"

namespace isc::detail {

constexpr char kBinaryBankMagic[] = "isc-bank-b3\n";
constexpr std::size_t kBinaryBankMagicSize = sizeof(kBinaryBankMagic) - 1;
/// The magics of older formats, which read_bank refuses with what to do:
/// b1 held D2 histograms where shell harmonics are now, b2 a fused
/// distance over the templates where it is now over the point sets.
constexpr const char* kOldBinaryBankMagics[] = {"isc-bank-b1\n", "isc-bank-b2\n"};

/// The nodes both formats share, written into and read from a FileStorage
/// (template_bank.cpp): vertices, every descriptor option, mode,
/// normalization and classes. read_bank_header throws IoError naming
/// `path` for a missing or bad node.
void write_bank_header(cv::FileStorage& fs, const TemplateBank& bank);
void read_bank_header(const cv::FileNode& root, const std::string& path, TemplateBank& bank);

/// The bank settings a file holds only where they apply (the table's
/// parameters with an `applies`: points > 0), each as its key's node;
/// where both formats put them (YAML after the templates, binary in the
/// header). read_bank_settings leaves a setting without its node as
/// read_bank_header set it (0) and throws IoError "<path>: bad '<key>'" for
/// a node that is not a positive int.
void write_bank_settings(cv::FileStorage& fs, const BankSettings& settings);
void read_bank_settings(const cv::FileNode& root, const std::string& path, BankSettings& settings);

/// The whole file's bytes for `bank`.
std::string encode_binary_bank(const TemplateBank& bank);

/// Reads a whole binary bank file's bytes; throws IoError "<path>: ..." for
/// anything but a sound file (wrong magic or byte order, a size beyond the
/// limit or beyond what the stream can inflate to, a damaged stream, a
/// checksum mismatch, a malformed payload). The payload is inflated into a
/// buffer that grows with the stream, never past the size claimed. The
/// result is checked as far as the payload goes (shapes of what it holds);
/// read_bank checks it against its options.
TemplateBank decode_binary_bank(const std::string& bytes, const std::string& path);

/// The payload's parser alone (no zlib, no checksum), for the fuzzer.
TemplateBank parse_binary_bank_payload(const char* data, std::size_t size, const std::string& path);

}  // namespace isc::detail
