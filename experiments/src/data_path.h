#pragma once
// Where a shipped file lies when the user names none (a default such as the MSL scene), so
// coulomb runs from any folder, installed or straight from its build tree.
#include <string>

namespace coulomb {

// `relative` is a path inside the data folder ("configs/scenes/msl.xml"). The first that
// exists of: `relative` from the current folder; $COULOMB_DATA/`relative`; the installed
// <prefix>/share/coulomb/`relative` beside <prefix>/bin/coulomb; the checkout the binary was
// built from. None existing: `relative` itself, so the error names the path the user expects.
std::string default_data_file(const std::string& relative);

}  // namespace coulomb
