#pragma once
// The VisionTunnel object list of the thesis (program 5.5): what omni-vision hands the gate.
#include <cstdint>

namespace coulomb {

enum class VisionId : std::int16_t {
  Ball = 100,
  TmPlayer = 10,
  OpPlayer = 20,
  TmGoalRight = 12,
  TmGoalLeft = 13,
  OpGoalRight = 22,
  OpGoalLeft = 23,
  TmOut = 14,
  OpOut = 24,
  LeftOut = 15,
  RightOut = 25,
  MidLine = 50,
  TmRightCorner = 16,
  TmLeftCorner = 17,
  OpRightCorner = 26,
  OpLeftCorner = 27,
  TmLeftFlagPost = 18,
  TmCenterFlagPost = 19,
  TmRightFlagPost = 30,
  Center = 51,
  OpLeftFlagPost = 28,
  OpCenterFlagPost = 29,
  OpRightFlagPost = 40,
  CoachChair = 80,
  Obstacle = 90,
  ReturnMarker = 150,
  HalfTimeColor = 160,
  Unknown = 200,
};

// Distance in metres from the robot centre, angle in degrees in the agent frame.
struct VisionObject {
  VisionId id{VisionId::Unknown};
  double distance{0.0};
  double angle{0.0};
};

}  // namespace coulomb
