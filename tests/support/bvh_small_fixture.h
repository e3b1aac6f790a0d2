// The small two-joint BVH file that the reader's tolerance and error tests rewrite: a
// 6-channel root, a 3-channel joint with an End Site, two frames.
#pragma once

namespace manimo::test {

inline const char* const kSmallBvh =
    "HIERARCHY\n"
    "ROOT hips\n"
    "{\n"
    "\tOFFSET 0 0 0\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "\tJOINT spine\n"
    "\t{\n"
    "\t\tOFFSET 0 10 0\n"
    "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
    "\t\tEnd Site\n"
    "\t\t{\n"
    "\t\t\tOFFSET 0 2 0\n"
    "\t\t}\n"
    "\t}\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.0333333\n"
    "1 2 3 0 0 0 90 0 0\n"
    "-1 0 0.5 0 0 90 0 45 0\n";

// A figure (animated) and a prop (still), as Blender writes an armature with two root
// bones: two ROOT hierarchies, three frames.
inline const char* const kTwoRoots =
    "HIERARCHY\n"
    "ROOT Hips\n{\n OFFSET 0 90 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation "
    "Xrotation Yrotation\n JOINT Spine\n {\n  OFFSET 0 20 0\n  CHANNELS 3 Zrotation Xrotation "
    "Yrotation\n  End Site\n  {\n   OFFSET 0 60 0\n  }\n }\n}\n"
    "ROOT Prop\n{\n OFFSET 50 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
    "Yrotation\n End Site\n {\n  OFFSET 0 10 0\n }\n}\n"
    "MOTION\nFrames: 3\nFrame Time: 0.04\n"
    "0 90 0 0 0 0 0 0 0 50 0 0 0 0 0\n"
    "1 91 2 10 0 5 20 0 0 50 0 0 0 0 0\n"
    "2 90 4 20 0 10 40 0 0 50 0 0 0 0 0\n";

}  // namespace manimo::test
