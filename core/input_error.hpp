#pragma once
// Bad user input: names the offending key (scene key, option or file) and the reason.
// The command line turns it into one line on stderr and exit code 2.
#include <stdexcept>
#include <string>

namespace packbed {

class InputError : public std::runtime_error {
 public:
  InputError(std::string key, const std::string& reason)
      : std::runtime_error(key.empty() ? reason : key + ": " + reason), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

}  // namespace packbed
