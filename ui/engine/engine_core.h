// The real engine behind the editor's hooks: core/space/space_builder.h, core/space/synthesis.h,
// core/space/space_file.h and core/bvh/bvh.h. SpaceView::engine_data holds a shared core::Space.
#pragma once
#include <memory>

#include "core/space/space.h"
#include "ui/model/engine.h"

namespace manimo::ui {

// Every hook catches exceptions escaping core and returns them as errors.
Engine make_core_engine();
Engine make_core_engine_unguarded();

// What the editor shows of a core Space: coordinates (all d of them in coords; the points
// hold the first two, y = 0 for a 1-D space), names (clip stems, "sample N"), labels (the
// clips' style labels; a dense sample takes the label of its heaviest source), quantities
// (the right wrist's end height and forward reach when the skeleton has a right wrist, and
// each sample's root travel).
SpaceView make_space_view(std::shared_ptr<const Space> space, const std::string& name);

}  // namespace manimo::ui
