// The recording reader (services/record/recording_format.hpp: what helix-replay and `helix record
// info | export` read): any bytes are refused with a reason or read to their end, never a crash;
// every record handed out names a topic of the header, and all their payloads fit in the file.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "fuzz_input.hpp"
#include "recording_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace helix;
  static const std::string path = (std::filesystem::temp_directory_path() /
                                   ("helix-fuzz-recording-" + std::to_string(::getpid()) + ".mcap"))
                                      .string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) fuzz::broken("cannot write " + path);
  if (size > 0 && std::fwrite(data, 1, size, f) != size) fuzz::broken("cannot write " + path);
  std::fclose(f);
  record::RecordingReader reader(path);
  if (!reader.ok()) {
    if (reader.reason.find(path) == std::string::npos) fuzz::broken("a reason without the file");
    return 0;
  }
  record::Record r;
  std::size_t payload = 0;
  while (reader.next(r)) {
    if (r.topic >= reader.header().topics.size()) fuzz::broken("a record of no topic");
    payload += r.payload.size();
    if (payload > size) fuzz::broken("more payload than the file holds");
  }
  return 0;
}
