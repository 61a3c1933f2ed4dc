#include "explain.h"

#include <cstdarg>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "coulomb/gate/scripted_gate.h"
#include "coulomb/protocol/names.h"
#include "coulomb/stack/agent_stack.h"
#include "coulomb/stack/snapshot.h"

namespace coulomb {
namespace {

using nlohmann::json;

json vec(const Vec2& v) { return json::array({v.x(), v.y()}); }

std::string fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

struct Run {
  Snapshot snapshot;
  TeamFile team;
  std::unique_ptr<AgentStack> stack;
};

Run run_snapshot(const ExplainOptions& o) {
  Run r{load_snapshot(o.snapshot_path), load_team_file(o.team_path), nullptr};
  const RawPercepts percepts = snapshot_percepts(r.snapshot, r.team.theta, Stamp{0});
  AgentConfig config;
  config.player_number = r.snapshot.player_number;
  config.role = r.snapshot.role;
  ScriptedGate gate = make_scripted_gate();
  gate.input->push(percepts);
  r.stack = std::make_unique<AgentStack>(config, r.team, std::move(gate.gate));
  r.stack->cycle(Stamp{0});
  return r;
}

json to_json(const Run& r) {
  const CycleTrace& t = r.stack->trace();
  const Theta& theta = r.team.theta;
  const DecisionTree& tree = r.stack->tree();
  json doc;
  doc["snapshot"] = {{"name", r.snapshot.name}, {"file", r.snapshot.file}, {"description", r.snapshot.description}};
  doc["team"] = {{"name", r.team.name}, {"color", to_string(r.team.color)}, {"tree", tree.name()}, {"tree_file", tree.source()}};
  doc["agent"] = {{"number", r.snapshot.player_number}, {"role", to_string(t.world.role)}};
  doc["game"] = {{"play", to_string(t.world.game.play)},
                 {"set_piece", to_string(t.world.game.set_piece)},
                 {"side", to_string(t.world.game.side)},
                 {"half", to_string(t.world.game.half)},
                 {"last_referee_command", to_string(t.world.game.last_command)},
                 {"goals_for", t.world.game.goals_for},
                 {"goals_against", t.world.game.goals_against}};
  doc["ball_owner"] = to_string(t.world.owner);
  const ArplScale& scale = r.stack->arpl();
  json bounds = json::array();
  for (int c = 0; c < kFuzzyClassCount; ++c) {
    const auto fc = static_cast<FuzzyDistance>(c);
    bounds.push_back({{"class", to_string(fc)}, {"from", scale.lower_bound(fc)},
                      {"to", c + 1 < kFuzzyClassCount ? json(scale.upper_bound(fc)) : json("inf")}});
  }
  doc["arpl_classes"] = bounds;
  json objects = json::array();
  for (int s = 0; s < kSlotCount; ++s) {
    const ArplObject& o = t.world.objects[s];
    if (!o.known()) continue;
    objects.push_back({{"slot", slot_name(s)},        {"kind", to_string(kind_of_slot(s))},
                       {"fuzzy", to_string(o.fuzzy)}, {"distance", o.distance},
                       {"angle", o.angle},            {"visible", o.visible},
                       {"source", to_string(o.source)}, {"ahead_fuzzy", to_string(o.ahead_fuzzy)}});
  }
  doc["objects"] = objects;
  json path = json::array();
  for (std::int16_t id : t.decision.path)
    path.push_back({{"node", id}, {"label", tree.label(id)}, {"line", tree.nodes()[static_cast<std::size_t>(id)].line}});
  doc["tree_path"] = path;
  json decision = {{"strategy", theta.strategies()[static_cast<std::size_t>(t.decision.strategy)]},
                   {"local", theta.locals()[static_cast<std::size_t>(t.decision.local)]},
                   {"atomic", to_string(t.decision.atomic)}};
  const ArplObject& vp = t.world.object(ObjectKind::VirtualPoint);
  decision["virtual_point"] = vp.known() ? json{{"distance", vp.distance}, {"angle", vp.angle}, {"source", to_string(vp.source)}}
                                         : json(nullptr);
  doc["decision"] = decision;
  json charges = {{"agent", t.charges.agent}};
  json fields;
  for (int j = 0; j < kVectorTypeCount; ++j) {
    const char* type = to_string(static_cast<VectorType>(j));
    json q = json::object();
    for (int k = 0; k < kObjectKindCount; ++k)
      if (t.charges.object[j][k] != 0.0) q[to_string(static_cast<ObjectKind>(k))] = t.charges.object[j][k];
    charges[type] = q;
    const Field& f = t.fields[j];
    json terms = json::array();
    for (const FieldTerm& term : f.terms)
      terms.push_back({{"object", slot_name(term.slot)}, {"charge", term.charge}, {"r", term.r},
                       {"angle", term.angle}, {"force", vec(term.force)}});
    fields[type] = {{"risk", f.risk}, {"vector", vec(f.vector)}, {"magnitude", f.magnitude()},
                    {"angle", f.magnitude() > 0.0 ? f.angle() : 0.0}, {"terms", terms}};
  }
  doc["charges"] = charges;
  doc["fields"] = fields;
  doc["psi"] = {{"chosen", to_string(t.psi.chosen)}, {"reason", to_string(t.psi.reason)},
                {"decision_vector", vec(t.psi.decision_vector)}, {"kick", t.psi.kick},
                {"kick_power", t.psi.kick_power},
                {"blocked_by", t.psi.blocking_slot >= 0 ? json(slot_name(t.psi.blocking_slot)) : json(nullptr)},
                {"choice_state", t.psi.choice_state >= 0 ? json(psi_choice_state_name(t.psi.choice_state)) : json(nullptr)},
                {"choice", to_string(t.psi.choice)}};
  doc["motion"] = {{"atomic", to_string(t.motion.atomic)}, {"speed", t.motion.speed},
                   {"velocity", vec(t.motion.velocity)},    {"omega", t.motion.omega},
                   {"kick", t.motion.kick},                 {"kick_power", t.motion.kick_power},
                   {"handler_on", t.motion.handler_on},     {"emergency", t.motion.emergency}};
  doc["wheel_speeds"] = {{"target", t.wheel_targets}, {"commanded", t.actuators.wheel_speeds},
                         {"note", "commanded = target after the motor acceleration profile over one cycle from rest"}};
  json faults = json::array();
  for (const FaultReport& f : t.faults)
    faults.push_back({{"reporter", to_string(f.reporter)}, {"channel", to_string(f.channel)},
                      {"kind", to_string(f.kind)}, {"slot", f.slot >= 0 ? json(slot_name(f.slot)) : json(nullptr)},
                      {"value", f.value}});
  doc["faults"] = faults;
  return doc;
}

std::string to_text(const Run& r) {
  const json d = to_json(r);
  std::ostringstream out;
  out << "snapshot " << d["snapshot"]["name"].get<std::string>() << "  (" << r.snapshot.file << ")\n";
  if (!r.snapshot.description.empty()) out << "  " << r.snapshot.description << "\n";
  out << "team " << r.team.name << " (" << to_string(r.team.color) << "), tree " << d["team"]["tree"].get<std::string>()
      << ", player " << int(r.snapshot.player_number) << " as " << d["agent"]["role"].get<std::string>() << "\n";
  const json& g = d["game"];
  out << "game: " << g["play"].get<std::string>() << ", set piece " << g["set_piece"].get<std::string>() << " ("
      << g["side"].get<std::string>() << "), half " << g["half"].get<std::string>() << ", score "
      << g["goals_for"].get<int>() << ":" << g["goals_against"].get<int>() << "; ball owner "
      << d["ball_owner"].get<std::string>() << "\n\n";
  out << "world (ARPL):\n" << fmt("  %-14s %-9s %9s %8s  %-8s %s\n", "object", "fuzzy", "distance", "angle", "source", "ahead");
  for (const json& o : d["objects"])
    out << fmt("  %-14s %-9s %8.2fm %7.1f°  %-8s %s\n", o["slot"].get<std::string>().c_str(),
               o["fuzzy"].get<std::string>().c_str(), o["distance"].get<double>(), o["angle"].get<double>(),
               o["source"].get<std::string>().c_str(), o["ahead_fuzzy"].get<std::string>().c_str());
  out << "\ntree path:\n";
  for (const json& p : d["tree_path"])
    out << fmt("  line %-4d %s\n", p["line"].get<int>(), p["label"].get<std::string>().c_str());
  const json& dec = d["decision"];
  out << "decision: strategy " << dec["strategy"].get<std::string>() << " -> local " << dec["local"].get<std::string>()
      << " -> atomic " << dec["atomic"].get<std::string>() << "\n";
  if (!dec["virtual_point"].is_null())
    out << fmt("  virtual point %.2f m at %.1f° (%s)\n", dec["virtual_point"]["distance"].get<double>(),
               dec["virtual_point"]["angle"].get<double>(), dec["virtual_point"]["source"].get<std::string>().c_str());
  out << "\nfields (eq. 2.2, q0 = " << d["charges"]["agent"].get<double>() << "):\n";
  for (const char* type : {"move", "kick"}) {
    const json& f = d["fields"][type];
    out << fmt("  F_%s = (%.3f, %.3f)  |F| = %.3f at %.1f°  k = %.3g\n", type, f["vector"][0].get<double>(),
               f["vector"][1].get<double>(), f["magnitude"].get<double>(), f["angle"].get<double>(), f["risk"].get<double>());
    for (const json& term : f["terms"])
      out << fmt("      %-14s q = %7.3g  r = %6.2f  θ = %7.1f°  -> (%8.3f, %8.3f)\n", term["object"].get<std::string>().c_str(),
                 term["charge"].get<double>(), term["r"].get<double>(), term["angle"].get<double>(),
                 term["force"][0].get<double>(), term["force"][1].get<double>());
  }
  const json& psi = d["psi"];
  out << "\nψ: F_T = F_" << psi["chosen"].get<std::string>() << " (" << psi["reason"].get<std::string>() << ")";
  if (!psi["blocked_by"].is_null()) out << ", cone blocked by " << psi["blocked_by"].get<std::string>();
  // At a choice point: which ψ state, and whether ψ's tests or the team's learned choice decided.
  if (!psi["choice_state"].is_null())
    out << "; choice point " << psi["choice_state"].get<std::string>() << ": "
        << (psi["choice"] == "rule" ? std::string("decided by ψ's tests") : "learned choice " + psi["choice"].get<std::string>());
  out << "\n";
  const json& m = d["motion"];
  out << fmt("motion: %s  speed %.2f m/s  velocity (%.2f, %.2f)  omega %.2f rad/s  handler %s  kick %s (power %.2f)%s\n",
             m["atomic"].get<std::string>().c_str(), m["speed"].get<double>(), m["velocity"][0].get<double>(),
             m["velocity"][1].get<double>(), m["omega"].get<double>(), m["handler_on"].get<bool>() ? "on" : "off",
             m["kick"].get<bool>() ? "yes" : "no", m["kick_power"].get<double>(), m["emergency"].get<bool>() ? "  EMERGENCY" : "");
  const json& w = d["wheel_speeds"];
  out << fmt("wheels: target (%.3f, %.3f, %.3f) m/s; commanded after one cycle of acceleration limits (%.3f, %.3f, %.3f)\n",
             w["target"][0].get<double>(), w["target"][1].get<double>(), w["target"][2].get<double>(),
             w["commanded"][0].get<double>(), w["commanded"][1].get<double>(), w["commanded"][2].get<double>());
  out << "faults: ";
  if (d["faults"].empty()) out << "none";
  for (const json& f : d["faults"])
    out << f["kind"].get<std::string>() << "(" << f["channel"].get<std::string>() << ") ";
  out << "\n";
  return out.str();
}

}  // namespace

std::string explain(const ExplainOptions& options) {
  const Run run = run_snapshot(options);
  return options.json ? to_json(run).dump(2) + "\n" : to_text(run);
}

}  // namespace coulomb
