// SPDX-License-Identifier: Apache-2.0
#include "tests/support/test_paths.h"

#include <cstdlib>
#include <filesystem>
#include <string>

namespace ddc::testing {
namespace {

namespace fs = std::filesystem;

std::string EnvOr(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return (value != nullptr && *value != '\0') ? std::string(value) : fallback;
}

// Single-quoted for /bin/sh; paths here come from our own configuration.
std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string TestDataDir() { return DDC_TEST_DATA_DIR; }

std::optional<std::string> SharedDatasetsDir() {
  const fs::path dir = EnvOr("DDC_SHARED_DATASETS", DDC_SHARED_DATASETS_DIR);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return std::nullopt;
  return dir.string();
}

std::optional<std::string> UnpackedSequenceDir(const std::string& sequence) {
  const auto archives = SharedDatasetsDir();
  if (!archives) return std::nullopt;
  const fs::path archive = fs::path(*archives) / (sequence + ".tar.xz");
  std::error_code ec;
  if (!fs::is_regular_file(archive, ec)) return std::nullopt;

  const fs::path root = EnvOr("DDC_UNPACKED_DATASETS", DDC_UNPACKED_DATASETS_DIR);
  const fs::path target = root / sequence;
  if (fs::is_directory(target, ec)) return target.string();

  fs::create_directories(root, ec);
  // Serialize concurrent test processes; extract beside the target and rename, so a killed
  // extraction never leaves a half-filled sequence folder behind.
  const fs::path staging = root / (".staging-" + sequence);
  const std::string command =
      "flock " + ShellQuote((root / ".lock").string()) + " sh -c " +
      ShellQuote("test -d " + ShellQuote(target.string()) + " || { rm -rf " +
                 ShellQuote(staging.string()) + " && mkdir -p " + ShellQuote(staging.string()) +
                 " && tar -C " + ShellQuote(staging.string()) + " -xJf " +
                 ShellQuote(archive.string()) + " && mv " +
                 ShellQuote((staging / sequence).string()) + " " + ShellQuote(target.string()) +
                 " && rm -rf " + ShellQuote(staging.string()) + "; }");
  if (std::system(command.c_str()) != 0) return std::nullopt;
  if (!fs::is_directory(target, ec)) return std::nullopt;
  return target.string();
}

std::string MissingSequenceMessage(const std::string& sequence) {
  return "shared sequence '" + sequence +
         "' not available (no ../shared/datasets or unpack failed): skipping the part that needs "
         "it";
}

}  // namespace ddc::testing
