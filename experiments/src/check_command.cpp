#include "check_command.h"

#include <libxml/parser.h>
#include <libxml/xmlschemas.h>

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "coulomb/bundle/manifest.h"
#include "coulomb/coach/coach_config.h"
#include "coulomb/core/errors.h"
#include "coulomb/core/xml_file.h"
#include "coulomb/decision/tree.h"
#include "coulomb/env/scene_config.h"
#include "coulomb/learning/experiment.h"
#include "coulomb/learning/mdp.h"
#include "coulomb/params/team_file.h"
#include "coulomb/stack/robot_config.h"
#include "coulomb/stack/snapshot.h"
#include "data_path.h"

namespace coulomb {
namespace {

struct Kind {
  const char* name;    // what the report calls it
  const char* schema;  // configs/schemas/<schema>.xsd
};

const std::map<std::string, Kind>& kinds() {
  static const std::map<std::string, Kind> k{
      {"coulomb-team", {"team", "team"}},           {"coulomb-tree", {"tree", "tree"}},
      {"coulomb-snapshot", {"snapshot", "snapshot"}}, {"coulomb-scene", {"scene", "scene"}},
      {"coulomb-experiment", {"experiment", "experiment"}}, {"coulomb-mdp", {"MDP", "mdp"}},
      {"coulomb-policy", {"policy", "policy"}},     {"coulomb-robot", {"robot", "robot"}},
      {"coulomb-coach", {"base-station", "coach"}}};
  return k;
}

// Every problem libxml2's validator finds, each with its line.
struct SchemaProblems {
  std::string file;
  std::vector<std::string> lines;
};

void collect(void* context, xmlErrorPtr e) {
  auto* p = static_cast<SchemaProblems*>(context);
  std::string message = e->message != nullptr ? e->message : "schema violation";
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  p->lines.push_back(p->file + (e->line > 0 ? ":" + std::to_string(e->line) : std::string()) + ": " + message);
}

// The schema's problems with `file` (none: it validates). Entities are never expanded and
// nothing is fetched from the network.
std::vector<std::string> schema_problems(const std::string& file, const std::string& schema_path) {
  SchemaProblems problems{file, {}};
  std::unique_ptr<xmlSchemaParserCtxt, void (*)(xmlSchemaParserCtxtPtr)> parser(xmlSchemaNewParserCtxt(schema_path.c_str()),
                                                                                 xmlSchemaFreeParserCtxt);
  if (!parser) return {schema_path + ": cannot read the schema"};
  std::unique_ptr<xmlSchema, void (*)(xmlSchemaPtr)> schema(xmlSchemaParse(parser.get()), xmlSchemaFree);
  if (!schema) return {schema_path + ": not a valid XML Schema"};
  std::unique_ptr<xmlDoc, void (*)(xmlDocPtr)> doc(xmlReadFile(file.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR |
                                                                                          XML_PARSE_NOWARNING),
                                                   xmlFreeDoc);
  if (!doc) return {};  // not well-formed: coulomb's reader names the line below
  std::unique_ptr<xmlSchemaValidCtxt, void (*)(xmlSchemaValidCtxtPtr)> valid(xmlSchemaNewValidCtxt(schema.get()),
                                                                              xmlSchemaFreeValidCtxt);
  xmlSchemaSetValidStructuredErrors(valid.get(), collect, &problems);
  xmlSchemaValidateDoc(valid.get(), doc.get());
  return problems.lines;
}

// coulomb's own reader for the kind: throws ConfigError at the first problem.
void read_as(const std::string& root, const std::string& file, const CheckOptions& o) {
  if (root == "coulomb-team") {
    const TeamFile team = load_team_file(file);
    (void)load_tree(team.tree_path, team.theta);  // a team is good only with its tree
  } else if (root == "coulomb-tree") {
    if (!o.team.empty()) (void)load_tree(file, load_team_file(o.team).theta);
  } else if (root == "coulomb-snapshot") {
    (void)load_snapshot(file);
  } else if (root == "coulomb-scene") {
    (void)load_scene_config(file);
  } else if (root == "coulomb-experiment") {
    (void)load_experiment(file);
  } else if (root == "coulomb-mdp") {
    (void)load_mdp(file);
  } else if (root == "coulomb-robot") {
    (void)load_robot_config(file, ChannelRegistry::with_builtin_channels());
  } else if (root == "coulomb-coach") {
    (void)load_coach_config(file, ChannelRegistry::with_builtin_channels());
  } else if (root == "coulomb-policy") {
    if (!o.mdp.empty()) (void)load_policy(file, load_mdp(o.mdp));
  }
}

// libxml2 prints what it does not hand to a structured handler: every problem is reported
// once, through `collect`, and nothing else reaches the terminal.
void quiet(void*, const char*, ...) {}
void quiet_structured(void*, xmlErrorPtr) {}

}  // namespace

int check_files(const CheckOptions& o, std::ostream& out, std::ostream& err) {
  xmlSetGenericErrorFunc(nullptr, quiet);
  xmlSetStructuredErrorFunc(nullptr, quiet_structured);
  int bad = 0;
  for (const std::string& file : o.files) {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) {  // an exported bundle
      try {
        verify_bundle(file);
      } catch (const ConfigError& e) {
        err << "coulomb: error: " << e.what() << "\n";
        ++bad;
        continue;
      }
      out << file << ": ok (bundle: every file matches " << kManifestName << ")\n";
      // verify_bundle made sure the team's tree is a file of the bundle.
      CheckOptions inside;
      inside.team = file + "/" + kBundleTeam;
      inside.files = {inside.team, load_team_file(inside.team).tree_path};
      if (std::filesystem::is_regular_file(file + "/scene.xml")) inside.files.push_back(file + "/scene.xml");
      bad += check_files(inside, out, err) > 0 ? 1 : 0;
      continue;
    }
    std::vector<std::string> problems;
    std::string root, note;
    try {
      root = XmlFile::load(file).root_name();
      const auto kind = kinds().find(root);
      if (kind == kinds().end()) {
        std::string known;
        for (const auto& [name, k] : kinds()) known += (known.empty() ? "" : ", ") + ("<" + name + ">");
        throw ConfigError(file, 1, "<" + root + "> is not a coulomb file (" + known + ")");
      }
      problems = schema_problems(file, default_data_file(std::string("configs/schemas/") + kind->second.schema + ".xsd"));
      if (problems.empty()) read_as(root, file, o);
      if (root == "coulomb-tree" && o.team.empty()) note = "; names not checked: give --team";
      if (root == "coulomb-policy" && o.mdp.empty()) note = "; states and actions not checked: give --mdp";
    } catch (const ConfigError& e) {
      problems.push_back(e.what());
    } catch (const std::exception& e) {  // a reader's own runtime or argument error
      problems.push_back(file + ": " + e.what());
    }
    if (problems.empty()) {
      out << file << ": ok (" << kinds().at(root).name << note << ")\n";
    } else {
      ++bad;
      for (const std::string& p : problems) err << "coulomb: error: " << p << "\n";
    }
  }
  return bad;
}

}  // namespace coulomb
