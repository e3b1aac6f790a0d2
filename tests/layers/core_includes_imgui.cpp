// Must not compile: core/ may not see ImGui (built only by the layer test).
#include <imgui.h>

#include "core/motion/motion.h"
int main() { return 0; }
