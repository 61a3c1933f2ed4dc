#pragma once
// Hot reload of the decision tree at a cycle boundary: the file is checked every
// `poll_cycles` cycles; a changed file that loads becomes the tree, one that does not is
// rejected with its file:line error and the last good tree stays active.
#include <memory>
#include <string>

#include "coulomb/decision/tree.h"

namespace coulomb {

class TreeReloader {
 public:
  enum class Outcome { Unchanged, Reloaded, Rejected };

  TreeReloader(std::string path, int poll_cycles);
  // The tree at `path` must load now: a robot does not start on a broken tree.
  std::shared_ptr<const DecisionTree> load_initial(const Theta& theta);
  Outcome poll(const Theta& theta);

  const std::shared_ptr<const DecisionTree>& tree() const { return tree_; }
  const std::string& last_error() const { return last_error_; }
  const std::string& path() const { return path_; }

 private:
  struct Version {
    long long mtime_ns{-1};
    long long size{-1};
    bool operator==(const Version& o) const { return mtime_ns == o.mtime_ns && size == o.size; }
  };
  Version stat_file() const;

  std::string path_;
  int poll_cycles_;
  int countdown_{0};
  Version seen_;
  std::shared_ptr<const DecisionTree> tree_;
  std::string last_error_;
};

}  // namespace coulomb
