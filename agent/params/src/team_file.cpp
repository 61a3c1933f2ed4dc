#include "coulomb/params/team_file.h"

#include <cstdio>
#include <cstring>
#include <optional>
#include <sstream>

#include "coulomb/core/atomic_write.h"
#include "coulomb/core/number_text.h"
#include "coulomb/core/xml_file.h"
#include "coulomb/protocol/names.h"

namespace coulomb {
namespace {

using tinyxml2::XMLElement;

Bounds parse_bounds(const XmlFile& f, const XMLElement& e, const char* name, Bounds fallback) {
  const auto text = f.optional_attr(e, name);
  if (!text) return fallback;
  std::istringstream in(*text);
  std::string lo, hi, extra;
  if (!(in >> lo >> hi) || (in >> extra))
    f.fail(e, std::string("'") + name + "' must be two numbers \"lower upper\", got \"" + *text + "\"");
  const Bounds b{f.parse_number(e, name, lo), f.parse_number(e, name, hi)};
  if (!(b.lower <= b.upper)) f.fail(e, std::string("'") + name + "' has lower bound above upper bound");
  return b;
}

void set_checked(const XmlFile& f, const XMLElement& e, Theta& theta, const std::string& param, double v) {
  const int i = theta.index_of(param);
  if (i < 0) f.fail(e, "unknown parameter " + param);
  const Bounds b = theta.info(static_cast<std::size_t>(i)).bounds;
  if (!b.contains(v)) {
    char msg[256];
    std::snprintf(msg, sizeof msg, "%s = %g is outside its bounds [%g, %g]", param.c_str(), v, b.lower, b.upper);
    f.fail(e, msg);
  }
  theta.set(static_cast<std::size_t>(i), v);
}

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

TeamFile parse(const XmlFile& f, const std::string& base_dir) {
  const XMLElement& root = f.root("coulomb-team", kTeamFormatVersion);
  f.only_attrs(root, {"format", "name", "color"});
  TeamFile team;
  team.name = f.attr(root, "name");
  const std::string color = f.attr(root, "color");
  const auto parsed_color = from_string<TeamColor>(color);
  if (!parsed_color) f.fail(root, "unknown team color '" + color + "' (Magenta or Cyan)");
  team.color = *parsed_color;

  // First pass: structure (which locals and strategies exist, bounds); second: values.
  std::vector<std::string> locals, strategies;
  std::vector<TreeParamSpec> tree_params;
  ThetaBounds bounds;
  const XMLElement* tree = nullptr;
  const XMLElement* agent = nullptr;
  const XMLElement* arpl = nullptr;
  const XMLElement* psi = nullptr;
  const XMLElement* bounds_element = nullptr;
  const XMLElement* world_model = nullptr;
  for (const XMLElement* e = root.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    auto once = [&](const XMLElement*& slot) {
      if (slot != nullptr) f.fail(*e, "<" + tag + "> given twice");
      slot = e;
    };
    if (tag == "tree") once(tree);
    else if (tag == "agent") once(agent);
    else if (tag == "arpl") once(arpl);
    else if (tag == "psi") once(psi);
    else if (tag == "world-model") once(world_model);
    else if (tag == "bounds") {
      once(bounds_element);
      f.only_attrs(*e, {"charge", "agent_charge", "risk"});
      bounds.charge = parse_bounds(f, *e, "charge", bounds.charge);
      bounds.agent_charge = parse_bounds(f, *e, "agent_charge", bounds.agent_charge);
      bounds.risk = parse_bounds(f, *e, "risk", bounds.risk);
    } else if (tag == "psi-choice") {
      // values in the second pass, once θ exists
    } else if (tag == "tree-param") {
      f.only_attrs(*e, {"name", "value", "min", "max"});
      if (e->FirstChild() != nullptr) f.fail(*e, "<tree-param> holds nothing but its attributes");
      const std::string name = f.attr(*e, "name");
      if (!valid_tree_param_name(name))
        f.fail(*e, "tree parameter name '" + name + "' must be lower-case letters, digits, '_' and '.', at most 48, starting with a letter");
      for (const TreeParamSpec& p : tree_params)
        if (p.name == name) f.fail(*e, "tree parameter '" + name + "' declared twice");
      if (tree_params.size() == kMaxTreeParams) f.fail(*e, "more than " + std::to_string(kMaxTreeParams) + " tree parameters");
      const Bounds b{f.number(*e, "min"), f.number(*e, "max")};
      // A range of one value is no search space (and would divide by zero in a learner's scale).
      if (!(b.lower < b.upper)) f.fail(*e, "tree parameter '" + name + "' needs min below max");
      tree_params.push_back({name, b});
    } else if (tag == "strategy" || tag == "local") {
      auto& names = tag == "strategy" ? strategies : locals;
      const std::string name = f.attr(*e, "name");
      for (const auto& n : names)
        if (n == name) f.fail(*e, tag + " '" + name + "' defined twice");
      names.push_back(name);
    } else {
      f.fail(*e, "unknown element <" + tag + "> in team file");
    }
  }
  if (tree == nullptr) f.fail(root, "team file has no <tree file=\"...\"/>");
  if (agent == nullptr) f.fail(root, "team file has no <agent charge=\"...\"/>");
  if (arpl == nullptr) f.fail(root, "team file has no <arpl tangent=\"...\" farthest=\"...\"/>");
  if (psi == nullptr) f.fail(root, "team file has no <psi .../>");
  if (strategies.empty()) f.fail(root, "team file defines no <strategy>");
  if (locals.empty()) f.fail(root, "team file defines no <local>");

  f.only_attrs(*tree, {"file"});
  const std::string tree_file = f.attr(*tree, "file");
  team.tree_path = !tree_file.empty() && tree_file[0] == '/' ? tree_file : base_dir + "/" + tree_file;

  team.theta = Theta(locals, strategies, bounds, tree_params);
  Theta& theta = team.theta;
  if (world_model != nullptr) {
    f.only_attrs(*world_model, {"localization"});
    if (world_model->FirstChild() != nullptr) f.fail(*world_model, "<world-model> holds nothing but its attributes");
    const std::string name = f.attr(*world_model, "localization");
    const std::optional<Localization> method = from_string<Localization>(name);
    if (!method) f.fail(*world_model, "localization '" + name + "' is none of arpl, two-flag, trilateration, particle-filter");
    team.localization = *method;
  }
  f.only_attrs(*agent, {"charge"});
  set_checked(f, *agent, theta, "agent_charge", f.number(*agent, "charge"));
  f.only_attrs(*arpl, {"tangent", "farthest", "learnable"});
  set_checked(f, *arpl, theta, "arpl.tangent", f.number(*arpl, "tangent"));
  set_checked(f, *arpl, theta, "arpl.farthest", f.number(*arpl, "farthest"));
  if (theta.arpl(ArplParam::Farthest) <= 2.0 * theta.arpl(ArplParam::Tangent))
    f.fail(*arpl, "arpl farthest point must lie well beyond the tangent point");
  if (f.optional_boolean(*arpl, "learnable").value_or(false)) {
    theta.set_learnable(static_cast<std::size_t>(theta.index_of("arpl.tangent")), true);
    theta.set_learnable(static_cast<std::size_t>(theta.index_of("arpl.farthest")), true);
  }
  {
    std::vector<const char*> allowed;
    for (int p = 0; p < kPsiParamCount; ++p) allowed.push_back(to_string(static_cast<PsiParam>(p)));
    f.only_attrs(*psi, allowed);
    for (const char* name : allowed) set_checked(f, *psi, theta, std::string("psi.") + name, f.number(*psi, name));
  }

  std::vector<const char*> vector_names;
  for (int v = 0; v < kVectorTypeCount; ++v) vector_names.push_back(to_string(static_cast<VectorType>(v)));
  for (const XMLElement* e = root.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "strategy") {
      std::vector<const char*> allowed{"name"};
      allowed.insert(allowed.end(), vector_names.begin(), vector_names.end());
      f.only_attrs(*e, allowed);
      const std::string name = f.attr(*e, "name");
      for (const char* v : vector_names) set_checked(f, *e, theta, "risk." + name + "." + v, f.number(*e, v));
    } else if (tag == "local") {
      f.only_attrs(*e, {"name"});
      const std::string name = f.attr(*e, "name");
      std::array<bool, kVectorTypeCount> given{};
      for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
        const auto type = from_string<VectorType>(c->Name());
        if (!type) f.fail(*c, std::string("unknown vector type <") + c->Name() + "> in local '" + name + "' (move, kick)");
        if (given[static_cast<std::size_t>(*type)]) f.fail(*c, std::string("<") + c->Name() + "> given twice in local '" + name + "'");
        given[static_cast<std::size_t>(*type)] = true;
        for (const tinyxml2::XMLAttribute* a = c->FirstAttribute(); a != nullptr; a = a->Next()) {
          const auto kind = from_string<ObjectKind>(a->Name());
          if (!kind) f.fail(*c, std::string("unknown object kind '") + a->Name() + "' in local '" + name + "'");
          const double q = f.parse_number(*c, a->Name(), a->Value());
          set_checked(f, *c, theta, "charge." + name + "." + c->Name() + "." + a->Name(), q);
        }
      }
    } else if (tag == "psi-choice") {
      f.only_attrs(*e, {"state", "choice"});
      if (e->FirstChild() != nullptr) f.fail(*e, "<psi-choice> holds nothing but its attributes");
      const std::string state_name = f.attr(*e, "state");
      const int state = psi_choice_state_of(state_name);
      if (state < 0) f.fail(*e, "unknown ψ state '" + state_name + "' (goal.aim.cone.pressure, e.g. Near.Shot.Open.Free)");
      const std::string choice_name = f.attr(*e, "choice");
      const std::optional<PsiChoice> choice = psi_choice_from_string(choice_name);
      // Rule is every state's default: a file names only the states a learner decided.
      if (!choice || *choice == PsiChoice::Rule) f.fail(*e, "ψ choice '" + choice_name + "' must be 'kick' or 'move'");
      if (theta.psi_choice(state) != PsiChoice::Rule) f.fail(*e, "ψ state '" + state_name + "' given twice");
      theta.set_psi_choice(state, *choice);
    } else if (tag == "tree-param") {
      set_checked(f, *e, theta, "tree." + f.attr(*e, "name"), f.number(*e, "value"));
    }
  }
  return team;
}


}  // namespace

TeamFile load_team_file(const std::string& path) { return parse(XmlFile::load(path), directory_of(path)); }

TeamFile parse_team_file(const std::string& text, const std::string& name, const std::string& base_dir) {
  return parse(XmlFile::parse(text, name), base_dir);
}

std::string team_file_to_xml(const TeamFile& team, const std::string& tree_reference) {
  const Theta& t = team.theta;
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n";
  out << "<coulomb-team format=\"" << kTeamFormatVersion << "\" name=\"" << xml_escape(team.name) << "\" color=\""
      << to_string(team.color) << "\">\n";
  out << "  <tree file=\"" << xml_escape(tree_reference) << "\"/>\n";
  const ThetaBounds& b = t.bounds();
  out << "  <bounds charge=\"" << exact_number_text(b.charge.lower) << " " << exact_number_text(b.charge.upper)
      << "\" agent_charge=\"" << exact_number_text(b.agent_charge.lower) << " " << exact_number_text(b.agent_charge.upper)
      << "\" risk=\"" << exact_number_text(b.risk.lower) << " " << exact_number_text(b.risk.upper) << "\"/>\n";
  out << "  <agent charge=\"" << exact_number_text(t.agent_charge()) << "\"/>\n";
  if (team.localization != Localization::Arpl) out << "  <world-model localization=\"" << to_string(team.localization) << "\"/>\n";
  const bool arpl_learnable = t.info(static_cast<std::size_t>(t.index_of("arpl.tangent"))).learnable;
  out << "  <arpl tangent=\"" << exact_number_text(t.arpl(ArplParam::Tangent)) << "\" farthest=\""
      << exact_number_text(t.arpl(ArplParam::Farthest)) << "\"" << (arpl_learnable ? " learnable=\"true\"" : "") << "/>\n";
  out << "  <psi";
  for (int p = 0; p < kPsiParamCount; ++p)
    out << " " << to_string(static_cast<PsiParam>(p)) << "=\"" << exact_number_text(t.psi(static_cast<PsiParam>(p))) << "\"";
  out << "/>\n";
  for (std::size_t s = 0; s < t.strategies().size(); ++s) {
    out << "  <strategy name=\"" << xml_escape(t.strategies()[s]) << "\"";
    for (int v = 0; v < kVectorTypeCount; ++v)
      out << " " << to_string(static_cast<VectorType>(v)) << "=\""
          << exact_number_text(t.risk(static_cast<int>(s), static_cast<VectorType>(v))) << "\"";
    out << "/>\n";
  }
  for (std::size_t l = 0; l < t.locals().size(); ++l) {
    out << "  <local name=\"" << xml_escape(t.locals()[l]) << "\">\n";
    for (int v = 0; v < kVectorTypeCount; ++v) {
      out << "    <" << to_string(static_cast<VectorType>(v));
      for (int k = 0; k < kObjectKindCount; ++k) {
        const double q = t.charge(static_cast<int>(l), static_cast<VectorType>(v), static_cast<ObjectKind>(k));
        if (q != 0.0) out << " " << to_string(static_cast<ObjectKind>(k)) << "=\"" << exact_number_text(q) << "\"";
      }
      out << "/>\n";
    }
    out << "  </local>\n";
  }
  for (int state = 0; state < kPsiChoiceStates; ++state)
    if (t.psi_choice(state) != PsiChoice::Rule)
      out << "  <psi-choice state=\"" << psi_choice_state_name(state) << "\" choice=\"" << to_string(t.psi_choice(state)) << "\"/>\n";
  for (std::size_t i = t.tree_param_base(); i < t.size(); ++i) {
    const ParameterInfo& p = t.info(i);
    out << "  <tree-param name=\"" << p.name.substr(5) << "\" value=\"" << exact_number_text(t.value(i)) << "\" min=\""
        << exact_number_text(p.bounds.lower) << "\" max=\"" << exact_number_text(p.bounds.upper) << "\"/>\n";
  }
  out << "</coulomb-team>\n";
  return out.str();
}

void write_team_file(const std::string& path, const TeamFile& team, const std::string& tree_reference) {
  write_file_atomically(path, team_file_to_xml(team, tree_reference));
}

}  // namespace coulomb
