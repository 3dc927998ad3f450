// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the persistent reasoning cache. The input is the file's content; it is loaded,
// one record appended, and loaded again (the torn-tail repair must keep the new record readable).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "ssr/core/clock.hpp"
#include "ssr/core/error.hpp"
#include "ssr/core/file_io.hpp"
#include "ssr/reasoning/cache_file.hpp"

namespace {

// This process's cache file (the pid keeps parallel fuzzers apart), removed when it exits.
struct ScratchFile {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("ssr_fuzz_cache_" + std::to_string(::getpid()) + ".jsonl");
  ~ScratchFile() {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace std::chrono_literals;
  static const ScratchFile scratch;
  const std::filesystem::path& path = scratch.path;
  ssr::write_file_atomic(path, std::string(reinterpret_cast<const char*>(data), size));
  ssr::FakeClock clock;
  try {
    ssr::reasoning::CacheFile file(path);
    file.load(clock, 24h);
    file.append({"fuzz|key", {{"category", "bed"}}, clock.now()});
    const auto after = ssr::reasoning::CacheFile(path).load(clock, 24h);
    if (after.records.empty() || after.records.back().key != "fuzz|key")
      std::abort();  // the append was lost
  } catch (const ssr::Error&) {
  }
  return 0;
}
