// scenario: the error every bad input becomes — file, JSON pointer, reason; the CLI prints it and
// exits with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace pedroute {

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, std::string pointer, std::string reason);
  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }  // JSON pointer, e.g. "/demand/0/count"
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, pointer_, reason_;
};

}  // namespace pedroute
