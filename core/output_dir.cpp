#include "core/output_dir.hpp"

#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace packbed {

namespace fs = std::filesystem;

OutputDir::OutputDir(std::string path) : path_(std::move(path)) {}

OutputDir::~OutputDir() {
  if (committed_) return;
  std::error_code ec;
  for (Entry& e : entries_) {
    e.stream.reset();
    fs::remove(e.temporary, ec);
  }
  if (created_ && fs::is_empty(path_, ec)) fs::remove(path_, ec);
}

std::ostream& OutputDir::file(const std::string& name) {
  for (Entry& e : entries_)
    if (e.name == name) return *e.stream;
  if (name.empty() || name.find('/') != std::string::npos)
    throw std::invalid_argument("OutputDir::file: '" + name + "' is not a plain file name");
  if (committed_) throw std::logic_error("OutputDir::file after commit");
  if (!fs::exists(path_)) {
    fs::create_directories(path_);
    created_ = true;
  } else if (!fs::is_directory(path_)) {
    throw std::runtime_error(path_ + ": exists and is not a directory");
  }
  Entry e;
  e.name = name;
  e.temporary = (fs::path(path_) / ("." + name + ".tmp" + std::to_string(::getpid()))).string();
  e.stream = std::make_unique<std::ofstream>(e.temporary, std::ios::binary);
  if (!*e.stream) throw std::runtime_error(e.temporary + ": cannot create file");
  e.stream->precision(17);
  entries_.push_back(std::move(e));
  return *entries_.back().stream;
}

void OutputDir::commit() {
  for (Entry& e : entries_) {
    e.stream->close();
    if (e.stream->fail()) throw std::runtime_error((fs::path(path_) / e.name).string() + ": write failed");
  }
  for (Entry& e : entries_) fs::rename(e.temporary, fs::path(path_) / e.name);
  committed_ = true;
}

}  // namespace packbed
