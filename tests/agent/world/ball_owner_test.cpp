#include "coulomb/world/ball_owner.h"

#include <gtest/gtest.h>

#include "test_world.h"

namespace coulomb {
namespace {

TEST(BallOwner, HandlerSensorMeansMe) {
  ArplWorld w;
  w.status.ball_in_handler = true;
  EXPECT_EQ(decide_ball_owner(w, false, nullptr, {}), BallOwner::Me);
}

TEST(BallOwner, BallInTheMouthMeansMe) {
  ArplWorld w;
  test::place(w, ObjectKind::Ball, 0, 0.3, 5.0);
  EXPECT_EQ(decide_ball_owner(w, false, nullptr, {}), BallOwner::Me);
  test::place(w, ObjectKind::Ball, 0, 0.3, 60.0);  // beside me, not in the mouth
  EXPECT_EQ(decide_ball_owner(w, false, nullptr, {}), BallOwner::Free);
}

TEST(BallOwner, NearestRobotToTheBallOwnsIt) {
  ArplWorld w;
  test::place(w, ObjectKind::Ball, 0, 3.0, 0.0);
  test::place(w, ObjectKind::Opponent, 1, 3.3, 0.0);
  EXPECT_EQ(decide_ball_owner(w, false, nullptr, {}), BallOwner::Opponent);
  test::place(w, ObjectKind::Teammate, 0, 3.0, 4.0);  // 0.21 m from the ball: nearer
  EXPECT_EQ(decide_ball_owner(w, false, nullptr, {}), BallOwner::Teammate);
}

TEST(BallOwner, IntranetAndCoachReportsCountWhenVisionCannotTell) {
  ArplWorld w;
  EXPECT_EQ(decide_ball_owner(w, false, nullptr, {}), BallOwner::Invisible);
  EXPECT_EQ(decide_ball_owner(w, true, nullptr, {}), BallOwner::Teammate);
  CoachWorldData coach;
  coach.ball_seen = true;
  coach.owner = BallOwner::Opponent;
  EXPECT_EQ(decide_ball_owner(w, false, &coach, {}), BallOwner::Opponent);
}

TEST(BallOwner, TheCoachSayingTheBallIsMineDoesNotOutweighMyOwnHandlerAndCamera) {
  // The coach's "Me" is my own claim a round trip old: with the ball neither in my handler nor
  // at my mouth it is not believed (it kept a robot "owning" a ball it had lost).
  ArplWorld w;
  w.objects[slot_of(ObjectKind::Ball, 0)] = test::seen(3.0, 40.0);
  CoachWorldData coach;
  coach.ball_seen = true;
  coach.owner = BallOwner::Me;
  EXPECT_EQ(decide_ball_owner(w, false, &coach, {}), BallOwner::Free);
  w.status.ball_in_handler = true;
  EXPECT_EQ(decide_ball_owner(w, false, &coach, {}), BallOwner::Me);
}

}  // namespace
}  // namespace coulomb
