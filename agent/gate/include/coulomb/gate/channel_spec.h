#pragma once
// One channel line of a robot or base-station file (<input channel="udp-intranet"
// listen="0.0.0.0:5100" key="team.key"/>): the channel's name in the ChannelRegistry and its
// options. Both files read their channel lines here, so a channel is written alike in both.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "coulomb/core/xml_file.h"
#include "coulomb/gate/channel_registry.h"
#include "coulomb/gate/gate.h"

namespace coulomb {

struct ChannelSpec {
  std::string channel;
  std::map<std::string, std::string> options;
};

// The folder of `file` with its trailing slash ("" for a bare name): where the channels of
// a file find the files their options name (a key file) when the name is relative.
std::string folder_of(const std::string& file);

// Reads an <input> or <output> element and builds the channel once (no device is opened),
// so an unknown channel or a bad option is a ConfigError naming the file and line now.
ChannelSpec read_channel_spec(const XmlFile& f, const tinyxml2::XMLElement& e, const ChannelRegistry& registry);

// A gate of these channels in order, not yet opened; `config_file` is the file they came from.
std::unique_ptr<Gate> make_gate(const std::vector<ChannelSpec>& inputs, const std::vector<ChannelSpec>& outputs,
                                const std::string& config_file, const ChannelRegistry& registry);

}  // namespace coulomb
