#include "coulomb/decision/tree_reloader.h"

#include <sys/stat.h>

#include "coulomb/core/errors.h"

namespace coulomb {

TreeReloader::TreeReloader(std::string path, int poll_cycles) : path_(std::move(path)), poll_cycles_(poll_cycles) {}

TreeReloader::Version TreeReloader::stat_file() const {
  struct stat st {};
  if (::stat(path_.c_str(), &st) != 0) return {};
  return {static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec, static_cast<long long>(st.st_size)};
}

std::shared_ptr<const DecisionTree> TreeReloader::load_initial(const Theta& theta) {
  seen_ = stat_file();
  tree_ = load_tree(path_, theta);
  countdown_ = poll_cycles_;
  return tree_;
}

TreeReloader::Outcome TreeReloader::poll(const Theta& theta) {
  if (poll_cycles_ <= 0 || --countdown_ > 0) return Outcome::Unchanged;
  countdown_ = poll_cycles_;
  const Version now = stat_file();
  if (now == seen_) return Outcome::Unchanged;
  seen_ = now;
  try {
    tree_ = load_tree(path_, theta);
    last_error_.clear();
    return Outcome::Reloaded;
  } catch (const ConfigError& e) {
    last_error_ = e.what();
    return Outcome::Rejected;
  }
}

}  // namespace coulomb
