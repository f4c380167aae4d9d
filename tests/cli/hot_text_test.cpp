// The program's code layout (cli/hot_text.ld, written by scripts/order-text):
// the functions the common commands run open .text, side by side in the listed
// order, and the list still names the program's functions (a stale list would
// silently bring the page faults back).
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/scratch_run.h"

namespace {

using yieldtrack::testing::run_command;
using yieldtrack::testing::scratch_folder;

// The function names of the list's lines "*(.text.NAME .text.startup.NAME)"
// (or "*(.text.unlikely.NAME)", a function's cold part), in order.
std::vector<std::string> listed_functions() {
  std::ifstream list(std::string(YIELDTRACK_SOURCE_DIR) + "/cli/hot_text.ld");
  std::vector<std::string> names;
  for (std::string line; std::getline(list, line);) {
    if (!line.starts_with("*(.text.") || !line.ends_with(")")) continue;
    std::string name = line.substr(8, line.find_first_of(" )") - 8);
    if (name.starts_with("unlikely.")) name.erase(0, 9);
    names.push_back(name);
  }
  return names;
}

// Symbol -> address of the program's code, from nm. A local name defined in
// several objects (a static clone such as f.isra.0) has no single address: 0.
std::map<std::string, std::uint64_t> program_symbols() {
  const auto nm =
      run_command(scratch_folder("hot_text"), "nm --defined-only " + std::string(YIELDTRACK_CLI));
  EXPECT_EQ(nm.code, 0) << nm.out;
  std::map<std::string, std::uint64_t> symbols;
  std::istringstream in(nm.out);
  for (std::string address, type, name; in >> address >> type >> name;)
    if (type == "t" || type == "T" || type == "W")
      symbols[name] = symbols.contains(name) ? 0 : std::stoull(address, nullptr, 16);
  return symbols;
}

struct Section {
  std::uint64_t address = 0, size = 0;
};

// The output section NAME of the program (size 0 when it has none), from objdump.
Section program_section(const std::string& name) {
  const auto headers =
      run_command(scratch_folder("hot_text"), "objdump -h " + std::string(YIELDTRACK_CLI));
  EXPECT_EQ(headers.code, 0) << headers.out;
  std::istringstream in(headers.out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string index, section, size, address;
    if (fields >> index >> section >> size >> address && section == name)
      return {std::stoull(address, nullptr, 16), std::stoull(size, nullptr, 16)};
  }
  return {};
}

TEST(HotText, TheListedFunctionsOpenTheTextInTheirOrder) {
  if (!YIELDTRACK_HOT_TEXT) GTEST_SKIP() << "built with YIELDTRACK_HOT_TEXT=OFF";
  const Section text = program_section(".text");
  ASSERT_GT(text.size, 0u);
  const auto symbols = program_symbols();
  std::uint64_t previous = text.address;
  int found = 0, out_of_order = 0;
  for (const std::string& name : listed_functions()) {
    const auto symbol = symbols.find(name);
    if (symbol == symbols.end() || symbol->second == 0) continue;
    ++found;
    if (symbol->second < previous) ++out_of_order;
    previous = symbol->second;
  }
  ASSERT_GT(found, 100);
  EXPECT_EQ(out_of_order, 0) << "of " << found << " listed functions";
  // The block ends where the last listed function starts: well inside .text,
  // and it holds main, which every command runs.
  EXPECT_LT(previous - text.address, text.size / 2) << "the listed functions are spread out";
  ASSERT_TRUE(symbols.contains("main"));
  EXPECT_GE(symbols.at("main"), text.address);
  EXPECT_LE(symbols.at("main"), previous);
}

// In the optimised build the list was written from, nearly every entry names a
// function of the program; after large changes to the code, run scripts/order-text.
TEST(HotText, TheListStillNamesTheProgramsFunctions) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || !defined(__OPTIMIZE__)
  GTEST_SKIP() << "the list names the functions of the optimised program; this build inlines "
                  "differently (sanitizers, -O0)";
#endif
  if (!YIELDTRACK_HOT_TEXT) GTEST_SKIP() << "built with YIELDTRACK_HOT_TEXT=OFF";
  const auto listed = listed_functions();
  const auto symbols = program_symbols();
  ASSERT_GT(listed.size(), 100u);
  std::size_t found = 0;
  for (const std::string& name : listed) found += symbols.contains(name) ? 1 : 0;
  EXPECT_GE(found, 0.9 * listed.size())
      << found << " of " << listed.size() << " listed functions are in the program: "
      << "run scripts/order-text";
}

}  // namespace
