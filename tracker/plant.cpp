#include <yieldtrack/tracker/plant.h>

namespace yieldtrack {

FactoredPlant::~FactoredPlant() = default;  // anchors the vtable here

}  // namespace yieldtrack
