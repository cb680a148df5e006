// libFuzzer target: the reference-table reader read_table (validation/reference_data.h), a CSV
// with '#' comments and one header line. The input is the file's bytes. An InputError is the
// expected answer to a malformed table; anything else is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <typeinfo>

#include "core/errors.h"
#include "validation/reference_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string file = "/tmp/fuzz_table." + std::to_string(::getpid()) + ".csv";
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const parallax::Table t = parallax::read_table(file);
    for (const auto& name : t.columns) t.column(name);  // what the checks do with a table
  } catch (const parallax::InputError&) {
    // the expected answer to a malformed table
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_table: %s escaped the reader: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}
