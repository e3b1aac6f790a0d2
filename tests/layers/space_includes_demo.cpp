// Must not compile: core/space may not see core/demo, which sits above it.
#include "core/demo/demo_library.h"
#include "core/space/space.h"
int main() { return 0; }
