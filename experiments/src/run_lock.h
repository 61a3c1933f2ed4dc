#pragma once
// One process at a time on a run folder: `train` (new or --resume) holds an exclusive flock on
// RUN/.lock for as long as it runs. Two resumes of one folder would both append the same rows.
#include <string>

namespace coulomb {

class RunFolderLock {
 public:
  // Throws std::invalid_argument naming the folder when another process holds it.
  explicit RunFolderLock(const std::string& dir);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_{-1};
};

}  // namespace coulomb
