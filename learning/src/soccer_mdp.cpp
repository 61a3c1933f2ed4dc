#include "coulomb/learning/soccer_mdp.h"

#include "coulomb/core/xml_file.h"

#include <tinyxml2.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "coulomb/core/atomic_write.h"
#include "coulomb/core/errors.h"
#include "coulomb/core/number_text.h"

namespace coulomb {
namespace {

const std::vector<std::string> kOwnerNames = {"Me", "Teammate", "Opponent", "Loose"};
const std::vector<std::string> kZoneNames = {"Attack", "Defence", "Midfield"};
const std::vector<std::string> kBallNames = {"At", "Near", "Mid", "Far"};
const std::vector<std::string> kSectorNames = {"Ahead", "Side", "Behind"};

// Mutually exclusive, so that a branch without a leaf can fall through to the tree's own
// block without another branch catching the state. Unseen objects compare false.
const std::vector<std::string> kOwnerTests = {"owner == Me", "owner == Teammate", "owner == Opponent",
                                              "owner == Free or owner == Invisible"};
const std::vector<std::string> kZoneTests = {"opp_goal <= SoFar", "own_goal <= SoFar and not (opp_goal <= SoFar)",
                                             "not (opp_goal <= SoFar) and not (own_goal <= SoFar)"};
const std::vector<std::string> kBallTests = {"ball <= TooNear", "ball > TooNear and ball <= Near",
                                             "ball > Near and ball <= SoFar", "not (ball <= SoFar)"};
const std::vector<std::string> kSectorTests = {"ball.abs_angle < 30", "ball.abs_angle >= 30 and ball.abs_angle < 90",
                                               "not (ball.abs_angle < 90)"};

const std::vector<std::string> kWithBall = {"Shoot", "Pass", "Dribble", "GotoGoal"};
const std::vector<std::string> kWithoutBall = {"GotoBall", "Intercept", "Support", "MarkOpponent"};

// A component's value: the first of its tests that holds (compiled once, on first use).
class ComponentTests {
 public:
  explicit ComponentTests(const std::vector<std::string>& tests) {
    for (const std::string& t : tests) tests_.push_back(Condition::compile(t));
  }
  int value(const ArplWorld& world) const {
    for (std::size_t i = 0; i < tests_.size(); ++i)
      if (tests_[i].evaluate(world)) return static_cast<int>(i);
    return static_cast<int>(tests_.size()) - 1;  // unreachable: the tests cover every world
  }

 private:
  std::vector<Condition> tests_;
};

}  // namespace

int SoccerAbstraction::owner_of(const ArplWorld& w) {
  static const ComponentTests tests(kOwnerTests);
  return tests.value(w);
}
int SoccerAbstraction::zone_of(const ArplWorld& w) {
  static const ComponentTests tests(kZoneTests);
  return tests.value(w);
}
int SoccerAbstraction::ball_of(const ArplWorld& w) {
  static const ComponentTests tests(kBallTests);
  return tests.value(w);
}
int SoccerAbstraction::sector_of(const ArplWorld& w) {
  static const ComponentTests tests(kSectorTests);
  return tests.value(w);
}

SoccerAbstraction::SoccerAbstraction(const Theta& theta) {
  for (const auto* group : {&kWithBall, &kWithoutBall})
    for (const std::string& name : *group) {
      const int local = theta.local_index(name);
      if (local < 0) throw std::invalid_argument("the soccer MDP needs the local decision '" + name + "' in the team's θ");
      names_.push_back(name);
      locals_.push_back(local);
    }
  for (const char* s : {"Attack", "CounterAttack"}) {
    const int i = theta.strategy_index(s);
    if (i < 0) throw std::invalid_argument(std::string("the soccer MDP needs the strategy '") + s + "'");
    strategies_ |= 1u << i;
  }
}

int SoccerAbstraction::state(const ArplWorld& w) const {
  return ((owner_of(w) * kSoccerZones + zone_of(w)) * kSoccerBalls + ball_of(w)) * kSoccerSectors + sector_of(w);
}

SoccerComponents SoccerAbstraction::components(int s) {
  SoccerComponents c;
  c.sector = s % kSoccerSectors;
  s /= kSoccerSectors;
  c.ball = s % kSoccerBalls;
  s /= kSoccerBalls;
  c.zone = s % kSoccerZones;
  c.owner = s / kSoccerZones;
  return c;
}

std::string SoccerAbstraction::state_name(int s) {
  const SoccerComponents c = components(s);
  return kOwnerNames[c.owner] + "/" + kZoneNames[c.zone] + "/" + kBallNames[c.ball] + "/" + kSectorNames[c.sector];
}

const std::string& SoccerAbstraction::owner_test(int v) { return kOwnerTests.at(static_cast<std::size_t>(v)); }
const std::string& SoccerAbstraction::zone_test(int v) { return kZoneTests.at(static_cast<std::size_t>(v)); }
const std::string& SoccerAbstraction::ball_test(int v) { return kBallTests.at(static_cast<std::size_t>(v)); }
const std::string& SoccerAbstraction::sector_test(int v) { return kSectorTests.at(static_cast<std::size_t>(v)); }

int SoccerAbstraction::action_of_local(int local) const {
  for (std::size_t a = 0; a < locals_.size(); ++a)
    if (locals_[a] == local) return static_cast<int>(a);
  return -1;
}

bool SoccerAbstraction::available(int s, int a) const {
  const bool with_ball = components(s).owner == 0;
  return with_ball == (a < static_cast<int>(kWithBall.size()));
}

std::string policy_subtree(const SoccerAbstraction& abstraction, const std::vector<int>& policy, const std::string& comment) {
  auto decided = [&](int owner, int zone, int ball, int sector) {
    const int s = ((owner * kSoccerZones + zone) * kSoccerBalls + ball) * kSoccerSectors + sector;
    return policy.at(static_cast<std::size_t>(s));
  };
  std::string out;
  for (int o = 0; o < kSoccerOwners; ++o) {
    std::string owner_body;
    for (int z = 0; z < kSoccerZones; ++z) {
      std::string zone_body;
      for (int b = 0; b < kSoccerBalls; ++b) {
        std::string ball_body;
        for (int s = 0; s < kSoccerSectors; ++s) {
          const int a = decided(o, z, b, s);
          if (a < 0) continue;
          ball_body += "        <if test=\"" + xml_escape(SoccerAbstraction::sector_test(s)) + "\"><local name=\"" +
                       abstraction.action_names()[static_cast<std::size_t>(a)] + "\"/></if>\n";
        }
        if (!ball_body.empty()) zone_body += "      <if test=\"" + xml_escape(SoccerAbstraction::ball_test(b)) + "\">\n" + ball_body + "      </if>\n";
      }
      if (!zone_body.empty()) owner_body += "    <if test=\"" + xml_escape(SoccerAbstraction::zone_test(z)) + "\">\n" + zone_body + "    </if>\n";
    }
    if (!owner_body.empty()) out += "  <if test=\"" + xml_escape(SoccerAbstraction::owner_test(o)) + "\">\n" + owner_body + "  </if>\n";
  }
  // An empty <if> does not load: a policy that decides nothing leaves only the comment.
  return "<!-- " + comment + " -->\n" + (out.empty() ? "" : "<if test=\"role == Player\">\n" + out + "</if>\n");
}

void write_policy_tree(const std::string& tree_path, const std::string& out_path, const SoccerAbstraction& abstraction,
                       const std::vector<int>& policy, const std::string& comment, const Theta& theta) {
  // The subtree goes in as text right after each block's start tag, so the rest of the file —
  // its comments, layout and unescaped conditions — stays as its author wrote it.
  using namespace tinyxml2;
  std::ifstream in(tree_path, std::ios::binary);
  if (!in) throw ConfigError(tree_path, 0, "cannot open the tree");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  XMLDocument doc;
  if (doc.Parse(text.c_str()) != XML_SUCCESS) throw ConfigError(tree_path, doc.ErrorLineNum(), doc.ErrorStr());
  std::vector<int> lines;
  for (const XMLElement* e = doc.RootElement()->FirstChildElement("strategy"); e != nullptr; e = e->NextSiblingElement("strategy")) {
    const char* name = e->Attribute("name");
    const int index = name != nullptr ? theta.strategy_index(name) : -1;
    if (index >= 0 && ((abstraction.strategies() >> index) & 1u) != 0) lines.push_back(e->GetLineNum());
  }
  if (lines.empty()) throw ConfigError(tree_path, 0, "the tree has no block for the MDP's strategies");
  std::string indented;
  std::istringstream subtree(policy_subtree(abstraction, policy, comment));
  for (std::string line; std::getline(subtree, line);) indented += "    " + line + "\n";
  // Insert from the last block up, so earlier positions stay valid.
  std::sort(lines.rbegin(), lines.rend());
  for (const int line : lines) {
    std::size_t at = 0;
    for (int n = 1; n < line; ++n) at = text.find('\n', at) + 1;
    const std::size_t tag = text.find("<strategy", at);
    const std::size_t end = text.find('>', tag);
    if (tag == std::string::npos || end == std::string::npos) throw ConfigError(tree_path, line, "cannot find the <strategy> tag");
    text.insert(end + 1, "\n" + indented);
  }
  parse_tree(text, out_path, theta);  // a written tree must load
  write_file_atomically(out_path, text);
}

std::string mdp_to_xml(const FiniteMdp& m) {
  std::string out = "<?xml version=\"1.0\"?>\n<coulomb-mdp format=\"1\" name=\"" + m.name + "\" gamma=\"" + exact_number_text(m.gamma) + "\">\n";
  for (int s = 0; s < m.state_count(); ++s)
    out += "  <state name=\"" + m.states[static_cast<std::size_t>(s)] + "\"" + (m.terminal[static_cast<std::size_t>(s)] ? " terminal=\"true\"" : "") + "/>\n";
  for (const std::string& a : m.actions) out += "  <action name=\"" + a + "\"/>\n";
  for (int s = 0; s < m.state_count(); ++s)
    for (int a = 0; a < m.action_count(); ++a)
      for (const MdpTransition& t : m.outcomes[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)])
        out += "  <transition from=\"" + m.states[static_cast<std::size_t>(s)] + "\" action=\"" + m.actions[static_cast<std::size_t>(a)] +
               "\" to=\"" + m.states[static_cast<std::size_t>(t.next)] + "\" probability=\"" + exact_number_text(t.probability) +
               "\" reward=\"" + exact_number_text(t.reward) + "\"/>\n";
  return out + "</coulomb-mdp>\n";
}

}  // namespace coulomb
