#pragma once
// Error types shared by readers, stages and hosts. Each kind maps to one command-line exit code.

#include <stdexcept>
#include <string>

namespace bimesh {

class Error : public std::runtime_error {
public:
  enum class Kind {
    Usage,      // a parameter or option is wrong (exit 2)
    Input,      // a file or input data cannot be used (exit 3)
    Failure,    // the stage could not produce a result (exit 4)
    Cancelled,  // the user asked to stop (exit 130)
  };

  Error(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const noexcept { return kind_; }

private:
  Kind kind_;
};

// A bad parameter value or an unknown key; the message names the parameter.
class ParamError : public Error {
public:
  explicit ParamError(const std::string& message) : Error(Kind::Usage, message) {}
};

// A file that cannot be read, or input data that a stage cannot work on; the message names the
// file (and line where it helps) or the input role.
class InputError : public Error {
public:
  explicit InputError(const std::string& message) : Error(Kind::Input, message) {}
};

// The algorithm ran but could not produce a valid result.
class StageFailure : public Error {
public:
  explicit StageFailure(const std::string& message) : Error(Kind::Failure, message) {}
};

class Cancelled : public Error {
public:
  Cancelled() : Error(Kind::Cancelled, "cancelled") {}
};

// Exit code of the command-line tool for an error kind.
int exitCodeFor(Error::Kind kind) noexcept;

}  // namespace bimesh
