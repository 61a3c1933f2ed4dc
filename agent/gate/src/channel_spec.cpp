#include "coulomb/gate/channel_spec.h"

#include <stdexcept>

#include "coulomb/core/errors.h"

namespace coulomb {

std::string folder_of(const std::string& file) {
  const auto slash = file.rfind('/');
  return slash == std::string::npos ? "" : file.substr(0, slash + 1);
}

ChannelSpec read_channel_spec(const XmlFile& f, const tinyxml2::XMLElement& e, const ChannelRegistry& registry) {
  const std::string tag = e.Name();
  ChannelSpec spec;
  spec.channel = f.attr(e, "channel");
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
    const std::string name = a->Name();
    if (name != "channel") spec.options[name] = a->Value();
  }
  if (e.FirstChildElement() != nullptr) f.fail(e, "<" + tag + "> holds no elements");
  try {
    const ChannelOptions options(spec.options, folder_of(f.name()));
    if (tag == "input") registry.create_input(spec.channel, options);
    else registry.create_output(spec.channel, options);
  } catch (const std::invalid_argument& err) {
    f.fail(e, "<" + tag + " channel=\"" + spec.channel + "\">: " + err.what());
  } catch (const ConfigError& err) {  // a file the channel reads (its key): named with this line
    f.fail(e, "<" + tag + " channel=\"" + spec.channel + "\">: " + err.what());
  }
  return spec;
}

std::unique_ptr<Gate> make_gate(const std::vector<ChannelSpec>& inputs, const std::vector<ChannelSpec>& outputs,
                                const std::string& config_file, const ChannelRegistry& registry) {
  auto gate = std::make_unique<Gate>();
  const std::string folder = folder_of(config_file);
  for (const ChannelSpec& s : inputs) gate->add_input(registry.create_input(s.channel, ChannelOptions(s.options, folder)));
  for (const ChannelSpec& s : outputs) gate->add_output(registry.create_output(s.channel, ChannelOptions(s.options, folder)));
  return gate;
}

}  // namespace coulomb
