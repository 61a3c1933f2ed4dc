#include "coulomb/coach/coach_agent.h"

#include <gtest/gtest.h>

#include "coulomb/params/team_file.h"
#include "coulomb/transfer/intranet.h"

namespace coulomb {
namespace {

// Five players' reports on an 18 x 12 m field, in the coach's team frame.
class CoachAgentTest : public ::testing::Test {
 protected:
  TeamFile team = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml");
  CoachAgent coach{team.theta};
  Stamp now = Stamp::from_seconds(10.0);

  // Player `number` at `position` facing `heading_deg`, seeing the ball at `ball` (if any)
  // and the ball's owner as `owner` with its own eyes.
  void report(int number, Vec2 position, double heading_deg, std::optional<Vec2> ball,
              BallOwner owner = BallOwner::Free, bool owning = false) {
    const LinePose pose{position, heading_deg};
    PlayerWorldData world;
    const std::array<Vec2, kReportedLineCount> nearest{Vec2(-9.0, position.y()), Vec2(9.0, position.y()),
                                                       Vec2(position.x(), 6.0), Vec2(position.x(), -6.0)};
    for (std::size_t i = 0; i < nearest.size(); ++i) world.lines[i] = LineSighting{true, false, seen_from(pose, nearest[i])};
    world.ball_seen = ball.has_value();
    if (ball) world.ball = seen_from(pose, *ball);
    world.owner = owner;
    const auto n = static_cast<std::uint8_t>(number);
    ASSERT_TRUE(coach.receive(encode_datagram(PlayerDatagram{n, world}), now));
    ASSERT_TRUE(coach.receive(encode_datagram(PlayerDatagram{n, BallOwningData{owning}}), now));
  }
  std::vector<CoachDatagram> decide() {
    std::vector<CoachDatagram> out;
    coach.decide(now, out);
    return out;
  }
  static const CoachWorldData* world_for(const std::vector<CoachDatagram>& out, int number) {
    for (const CoachDatagram& d : out)
      if (d.target_player == number)
        if (const auto* w = std::get_if<CoachWorldData>(&d.payload)) return w;
    return nullptr;
  }
  static int strategy_for(const std::vector<CoachDatagram>& out, int number) {
    for (const CoachDatagram& d : out)
      if (d.target_player == number)
        if (const auto* s = std::get_if<StrategyData>(&d.payload)) return s->strategy;
    return -1;
  }
};

TEST_F(CoachAgentTest, ABallOnePlayerSeesIsHandedToAPlayerThatDoesNotSeeIt) {
  const Vec2 ball(3.0, 1.0);
  report(1, Vec2(-8.5, 0.0), 0.0, std::nullopt);  // the keeper, ball out of its range
  report(2, Vec2(1.0, 1.0), 90.0, ball);
  const auto out = decide();
  ASSERT_TRUE(coach.ball().has_value());
  EXPECT_NEAR((*coach.ball() - ball).norm(), 0.0, 1e-9);
  const CoachWorldData* keeper = world_for(out, 1);
  ASSERT_NE(keeper, nullptr);
  ASSERT_TRUE(keeper->ball_seen);
  // In the keeper's own frame: 11.5 m ahead, 1 m to the left.
  const Vec2 seen = polar_to_vec(keeper->ball.distance, keeper->ball.angle);
  EXPECT_NEAR(seen.x(), 11.5, 1e-9);
  EXPECT_NEAR(seen.y(), 1.0, 1e-9);
}

TEST_F(CoachAgentTest, TheNearerSightingOfTheBallWeighsMore) {
  report(2, Vec2(0.0, 0.0), 0.0, Vec2(1.0, 0.0));  // 1 m away: weight 1 / 1.25
  report(3, Vec2(-4.0, 0.0), 0.0, Vec2(1.2, 0.0));  // 5.2 m away: weight 1 / 27.29
  decide();
  ASSERT_TRUE(coach.ball().has_value());
  EXPECT_GT(coach.ball()->x(), 1.0);
  EXPECT_LT(coach.ball()->x(), 1.02);
}

TEST_F(CoachAgentTest, AHolderIsToldMeAndItsTeammatesTeammateAndTheTeamAttacks) {
  report(2, Vec2(2.0, 0.0), 0.0, Vec2(2.3, 0.0), BallOwner::Me, true);
  report(3, Vec2(0.0, 3.0), 0.0, Vec2(2.3, 0.0), BallOwner::Teammate);
  const auto out = decide();
  EXPECT_EQ(coach.possession(), TeamPossession::Ours);
  EXPECT_EQ(coach.holder(), 2);
  EXPECT_EQ(world_for(out, 2)->owner, BallOwner::Me);
  EXPECT_EQ(world_for(out, 3)->owner, BallOwner::Teammate);
  EXPECT_EQ(strategy_for(out, 4), team.theta.strategy_index("Attack"));  // ball in their half
}

TEST_F(CoachAgentTest, AnOpponentOnTheBallAsTheNearestPlayerSeesItMeansDefend) {
  report(2, Vec2(-3.0, 0.0), 0.0, Vec2(-2.0, 0.0), BallOwner::Opponent);
  report(3, Vec2(-7.0, 0.0), 0.0, Vec2(-2.0, 0.0), BallOwner::Free);  // farther: outvoted
  const auto out = decide();
  EXPECT_EQ(coach.possession(), TeamPossession::Theirs);
  EXPECT_EQ(world_for(out, 5)->owner, BallOwner::Opponent);
  EXPECT_EQ(strategy_for(out, 5), team.theta.strategy_index("Defend"));
}

TEST_F(CoachAgentTest, StaleReportsAreNotFusedAndAnUnseenBallKeepsTheStrategy) {
  report(2, Vec2(2.0, 0.0), 0.0, Vec2(-2.0, 0.0), BallOwner::Opponent);
  decide();
  const int defend = team.theta.strategy_index("Defend");
  ASSERT_EQ(coach.strategy(), defend);
  now = now + Stamp::from_seconds(0.5);  // past the report lifetime
  const auto out = decide();
  EXPECT_FALSE(coach.ball().has_value());
  EXPECT_EQ(coach.possession(), TeamPossession::Unknown);
  EXPECT_EQ(coach.strategy(), defend);
  ASSERT_NE(world_for(out, 2), nullptr);
  EXPECT_FALSE(world_for(out, 2)->ball_seen);
  EXPECT_EQ(world_for(out, 2)->owner, BallOwner::Invisible);
}

TEST_F(CoachAgentTest, APlayerItCannotPlaceGetsTheStrategyButNoBall) {
  report(2, Vec2(2.0, 0.0), 0.0, Vec2(3.0, 0.0));
  PlayerWorldData blind;  // no lines: nowhere on the field
  ASSERT_TRUE(coach.receive(encode_datagram(PlayerDatagram{4, blind}), now));
  const auto out = decide();
  ASSERT_NE(world_for(out, 4), nullptr);
  EXPECT_FALSE(world_for(out, 4)->ball_seen);
  EXPECT_GE(strategy_for(out, 4), 0);
  EXPECT_TRUE(world_for(out, 2)->ball_seen);
}

TEST_F(CoachAgentTest, AnythingButAPlayersReportIsRefusedAndCounted) {
  RawDatagram garbage;
  garbage.size = 7;
  EXPECT_FALSE(coach.receive(garbage, now));
  EXPECT_FALSE(coach.receive(encode_datagram(CoachDatagram{2, StrategyData{1}}), now));
  EXPECT_FALSE(coach.receive(encode_datagram(PlayerDatagram{9, BallOwningData{true}}), now));
  EXPECT_FALSE(coach.receive(encode_datagram(PlayerDatagram{0, BallOwningData{true}}), now));
  EXPECT_EQ(coach.refused(), 4u);
  decide();
  EXPECT_EQ(coach.holder(), 0);  // none of them made anybody the holder
}

}  // namespace
}  // namespace coulomb
