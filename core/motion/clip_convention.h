// A clip's axis and length convention, how it is detected, and the conversion to the one
// convention the engine works in: Y up, centimetres (Bandai's and BVH's usual choice).
// Detection looks at the body itself: the up axis is the one along which the body is
// tallest frame by frame (a walk's horizontal spread per frame is a stride, well under its
// height), and the unit follows from that height (a person is 1-2.5 m tall).
#pragma once
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "core/base/result.h"
#include "core/motion/motion.h"

namespace manimo {

enum class UpAxis { Y, Z };  // the positive axis pointing up; Z-up keeps right-handedness
enum class LengthUnit { Centimetre, Metre, Inch };

struct ClipConvention {
  UpAxis up = UpAxis::Y;
  LengthUnit unit = LengthUnit::Centimetre;
  bool operator==(const ClipConvention& o) const { return up == o.up && unit == o.unit; }
  bool operator!=(const ClipConvention& o) const { return !(*this == o); }
};

// What the user asked for: nullopt = detect ("auto").
struct ConventionChoice {
  std::optional<UpAxis> up;
  std::optional<LengthUnit> unit;
};

// "--up auto|y|z" and "--unit auto|cm|m|in" values; errors name the option and the value.
Result<ConventionChoice> parse_convention_choice(const std::string& up, const std::string& unit);

const char* up_axis_name(UpAxis up);                   // "Y-up", "Z-up"
const char* unit_name(LengthUnit unit);                // "cm", "m", "in"
double centimetres_per_unit(LengthUnit unit);          // 1, 100, 2.54
std::string convention_name(const ClipConvention& c);  // "Z-up, m"

struct ConventionGuess {
  ClipConvention convention;
  double height = 0;         // median per-frame body height along the up axis, file units
  bool unit_certain = true;  // false when there is no body to measure or its height fits no
                             // unit: the default (Y-up, cm) is kept
};

// Median over (up to 64 evenly spread) frames of the body's extent along Y and along Z,
// measured over the body: the subtree of the first joint with two or more children (so a
// static scene root far from the body does not count). Z-up when the body is 1.2 times
// taller along Z than along Y. Skeletons of fewer than 8 joints or without a branching
// joint keep the default. Motions without frames use the rest pose.
ConventionGuess detect_convention(const Motion& motion);

// Turns source coordinates (x, y, z) into internal ones: Z-up (x, y, z) -> (x, z, -y), then
// scaled to centimetres. The inverse of Blender's BVH import with its default axes.
Eigen::Matrix3d to_internal_matrix(const ClipConvention& source);

// Converts every OFFSET, End Site, translation and rotation (conjugated, so the rest pose
// stays a rest pose and world positions map by to_internal_matrix). Euler channel layouts
// are kept; the BVH writer picks angles for the new rotations.
void convert_to_internal(Motion& motion, const ClipConvention& source);
void convert_from_internal(Motion& motion, const ClipConvention& target);

}  // namespace manimo
