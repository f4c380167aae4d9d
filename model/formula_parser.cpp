// The per-thread cache of compiled formulas (see formula_parser.h).
#include "model/formula_parser.h"

#include <algorithm>
#include <numbers>
#include <unordered_map>
#include <utility>

#include "model/formula_enclosure.h"

namespace yieldtrack {

namespace {

// The parsers of one thread, keyed by the address of the formula they belong
// to. Each entry holds a weak reference to its formula: an entry whose
// formula has expired is never returned (a new formula at the same address
// gets a new parser), and expired entries are dropped when the cache doubles.
class ParserCache {
 public:
  FormulaParser* find(const void* key) {
    if (key == last_key_ && !last_entry_->owner.expired()) return last_entry_->parser.get();
    auto it = entries_.find(key);
    if (it == entries_.end() || it->second.owner.expired()) return nullptr;
    return remember(key, it->second);
  }

  FormulaParser* insert(const std::shared_ptr<const void>& owner,
                        std::unique_ptr<FormulaParser> parser) {
    if (entries_.size() >= sweep_at_) sweep();
    Entry& entry = entries_[owner.get()];
    entry.owner = owner;
    entry.parser = std::move(parser);
    return remember(owner.get(), entry);
  }

 private:
  struct Entry {
    std::weak_ptr<const void> owner;
    std::unique_ptr<FormulaParser> parser;
  };

  FormulaParser* remember(const void* key, Entry& entry) {
    last_key_ = key;
    last_entry_ = &entry;
    return entry.parser.get();
  }

  void sweep() {
    std::erase_if(entries_, [](const auto& item) { return item.second.owner.expired(); });
    sweep_at_ = std::max<std::size_t>(64, 2 * entries_.size());
    last_key_ = nullptr;
    last_entry_ = nullptr;
  }

  std::unordered_map<const void*, Entry> entries_;
  std::size_t sweep_at_ = 64;
  const void* last_key_ = nullptr;
  Entry* last_entry_ = nullptr;  // unordered_map nodes are stable until erased
};

ParserCache& this_thread_cache() {
  thread_local ParserCache cache;
  return cache;
}

}  // namespace

std::unique_ptr<FormulaParser> build_parser(const FormulaSource& source) {
  auto compiled = std::make_unique<FormulaParser>();
  mu::Parser& parser = compiled->parser;
  define_sign_operators(parser);
  parser.DefineVar(source.variable, &compiled->variable);
  parser.DefineConst("pi", std::numbers::pi);
  for (const auto& [name, value] : source.constants)
    if (name != "pi") parser.DefineConst(name, value);
  parser.SetExpr(source.expression);
  return compiled;
}

FormulaParser& thread_parser(const std::shared_ptr<const void>& owner,
                             const FormulaSource& source) {
  ParserCache& cache = this_thread_cache();
  if (FormulaParser* parser = cache.find(owner.get())) return *parser;
  return *cache.insert(owner, build_parser(source));
}

void adopt_thread_parser(const std::shared_ptr<const void>& owner,
                         std::unique_ptr<FormulaParser> parser) {
  this_thread_cache().insert(owner, std::move(parser));
}

}  // namespace yieldtrack
