// Must compile: the control for the layer tests (render sees the scene contract and core).
#include "core/base/result.h"
#include "core/motion/motion.h"
#include "render/scene/scene.h"
int main() { return 0; }
