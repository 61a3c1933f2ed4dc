#include "coulomb/gate/synthetic_camera.h"

#include <cmath>

#include "coulomb/core/angle.h"

namespace coulomb {

void SyntheticCamera::read(Stamp now, RawPercepts& into, FaultReports&) {
  const double t = now.seconds();
  into.vision_fresh = true;
  into.encoders.fresh = true;
  into.encoders.speeds = {0.3, -0.3, 0.0};
  into.vision.push_back({VisionId::Ball, 2.5 + 0.5 * std::sin(t), normalize_deg(40.0 * t)});
  for (int i = 0; i < 4; ++i) into.vision.push_back({VisionId::TmPlayer, 3.0 + i, -150.0 + 70.0 * i});
  for (int i = 0; i < 5; ++i)
    into.vision.push_back({VisionId::OpPlayer, 2.0 + 1.5 * i + 0.2 * std::sin(t + i), -60.0 + 30.0 * i});
  into.vision.push_back({VisionId::OpGoalLeft, 7.0, 8.0});
  into.vision.push_back({VisionId::OpGoalRight, 7.0, -8.0});
  into.vision.push_back({VisionId::TmGoalLeft, 11.0, 175.0});
  into.vision.push_back({VisionId::TmGoalRight, 11.0, -175.0});
  into.vision.push_back({VisionId::TmOut, 11.0, 180.0});
  into.vision.push_back({VisionId::OpOut, 7.0, 0.0});
  into.vision.push_back({VisionId::LeftOut, 4.0, 90.0});
  into.vision.push_back({VisionId::RightOut, 8.0, -90.0});
  into.vision.push_back({VisionId::MidLine, 2.0, 180.0});
  into.vision.push_back({VisionId::Center, 2.2, 170.0});
  into.vision.push_back({VisionId::OpLeftCorner, 8.0, 30.0});
  into.vision.push_back({VisionId::OpRightCorner, 10.0, -50.0});
  into.vision.push_back({VisionId::Obstacle, 5.0, 120.0});
  if (first_) {
    into.referee.push_back(RefereeCommand::FirstHalf);
    into.referee.push_back(RefereeCommand::Start);
    first_ = false;
  }
  for (const RawDatagram& d : datagrams_) into.datagrams.push_back(d);
}

}  // namespace coulomb
