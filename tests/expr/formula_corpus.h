// The formulas users write, collected from the repository's examples, manual,
// Python module and tests (JSON keys that hold formulas, AgeFunction::formula
// and make_formula_reference calls, --initial-profile options), and a seeded
// generator of random formulas over the whole grammar (operators without
// parentheses, so that precedence and associativity decide the value).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace yieldtrack::corpus {

inline std::vector<std::string> repository_formulas(const std::string& root,
                                                    const std::vector<const char*>& folders = {
                                                        "examples", "docs", "python", "tests",
                                                        "README.md"}) {
  struct Pattern {
    std::regex regex;
    std::vector<int> groups;  // the groups that hold formulas
  };
  static const Pattern patterns[] = {
      {std::regex(
           R"rx("(mortality|birth_kernel|output_weight|initial_profile|formula|y|derivative|weight|demand|x0)"\s*:\s*"([^"\\]*)")rx"),
       {2}},
      {std::regex(R"rx(formula\(\s*"([^"\\]*)")rx"), {1}},
      {std::regex(R"rx(make_formula_reference\(\s*"([^"\\]*)",\s*"([^"\\]*)")rx"), {1, 2}},
      {std::regex(R"rx(--initial-profile[ =]+['"]([^'"]*)['"])rx"), {1}},
  };
  std::set<std::string> found;
  for (const char* folder : folders) {
    const std::filesystem::path base = std::filesystem::path(root) / folder;
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_regular_file(base))
      files.push_back(base);
    else if (std::filesystem::is_directory(base))
      for (const auto& entry : std::filesystem::recursive_directory_iterator(base))
        if (entry.is_regular_file()) files.push_back(entry.path());
    for (const auto& file : files) {
      const std::string ext = file.extension().string();
      if (ext != ".json" && ext != ".md" && ext != ".py" && ext != ".cpp" && ext != ".h") continue;
      std::ifstream in(file);
      std::stringstream text;
      text << in.rdbuf();
      const std::string s = text.str();
      for (const Pattern& p : patterns)
        for (auto it = std::sregex_iterator(s.begin(), s.end(), p.regex);
             it != std::sregex_iterator(); ++it)
          for (const int g : p.groups) {
            const std::string f = (*it)[g].str();
            if (!f.empty() && f.size() < 200) found.insert(f);
          }
    }
  }
  return {found.begin(), found.end()};
}

class RandomFormulas {
 public:
  explicit RandomFormulas(std::uint64_t seed) : rng_(seed) {}

  std::string next(int depth = 4) {
    if (depth <= 0 || below(5) == 0) return atom();
    switch (below(9)) {
      case 0:
      case 1:
      case 2: {  // a chain of binary operators, no parentheses
        std::string s = next(depth - 1);
        for (int k = below(3); k >= 0; --k) s += spaced(binary()) + next(depth - 1);
        return s;
      }
      case 3:
        return (below(2) ? "-" : "+") + next(depth - 1);
      case 4:
        return "(" + next(depth - 1) + ")";
      case 5:
        return next(depth - 1) + spaced("?") + next(depth - 1) + spaced(":") + next(depth - 1);
      case 6: {
        static const char* unary[] = {"sin",   "cos",  "exp",  "log",  "ln",   "sqrt",
                                      "abs",   "sign", "rint", "tanh", "atan", "log2",
                                      "log10", "sinh", "cosh", "tan",  "asin", "acos"};
        return std::string(unary[below(18)]) + "(" + next(depth - 1) + ")";
      }
      case 7: {
        static const char* many[] = {"min", "max", "sum", "avg"};
        std::string s = std::string(many[below(4)]) + "(" + next(depth - 1);
        for (int k = below(3); k > 0; --k) s += "," + next(depth - 1);
        return s + ")";
      }
      default:
        return "atan2(" + next(depth - 1) + "," + next(depth - 1) + ")";
    }
  }

 private:
  int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  std::string spaced(const std::string& op) { return below(2) ? op : " " + op + " "; }
  std::string binary() {
    static const char* ops[] = {
        "+", "-", "*", "/", "^", "<", "<=", ">", ">=", "==", "!=", "&&", "||"};
    const int k = below(20);
    return ops[k < 13 ? k : k % 5];  // + - * / ^ more often
  }
  std::string atom() {
    switch (below(7)) {
      case 0:
      case 1:
        return "a";
      case 2:
        return below(2) ? "c1" : "c2";
      case 3:
        return "pi";
      case 4:
        return std::to_string(below(4));
      case 5: {
        static const char* numbers[] = {"0.5", "1.5", ".25", "2.", "1e-3", "3E2", "0.1", "1.37"};
        return numbers[below(8)];
      }
      default:
        return std::to_string(below(10)) + "." + std::to_string(below(100));
    }
  }
  std::mt19937_64 rng_;
};

}  // namespace yieldtrack::corpus
