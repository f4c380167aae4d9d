// The umbrella header on its own: it must compile and link with nothing
// else included (the docs_compile test builds this program).
#include <yieldtrack/yieldtrack.h>

int main() {
  const yieldtrack::InputError error("field", "value", "rule");
  return error.field() == "field" ? 0 : 1;
}
