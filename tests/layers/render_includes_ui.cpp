// Must not compile: render/ may not see ui/ (built only by the layer test).
#include "render/scene/scene.h"
#include "ui/model/playback.h"
int main() { return 0; }
