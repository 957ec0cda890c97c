#pragma once
// An output directory written all-or-nothing: files go to temporary names inside the directory and are
// renamed into place by commit(). Without commit (an error on the way), the destructor removes the
// temporaries, and the directory too if this object created it and it is left empty.
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace packbed {

class OutputDir {
 public:
  explicit OutputDir(std::string path);  // touches nothing on disk until the first file()
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // The stream for `name` (a plain file name inside the directory); the same stream on repeated calls.
  std::ostream& file(const std::string& name);
  // Flush, check and rename every file into place; throws std::runtime_error if any write failed.
  void commit();

  const std::string& path() const { return path_; }

 private:
  struct Entry {
    std::string name, temporary;
    std::unique_ptr<std::ofstream> stream;
  };
  std::string path_;
  bool created_ = false, committed_ = false;
  std::vector<Entry> entries_;
};

}  // namespace packbed
