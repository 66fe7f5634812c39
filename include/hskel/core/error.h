// Error taxonomy of hskel (STYLE.md "Errors"). The library never prints and never exits: every failure is
// one of these exceptions, with a message a user can act on (what went wrong, which file/vertex/pose, what
// to do). Expected outcomes (an optimiser that stopped early, a warning about a repaired mesh) are reported
// as data or through the Reporter, not thrown.
#pragma once

#include <stdexcept>
#include <string>

namespace hskel {

// Base of every exception thrown by hskel.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The caller's input violates a documented precondition (bad index, empty mesh, NaN coordinates, ...).
class InvalidInput : public Error {
 public:
  using Error::Error;
};

// A numerical solve failed (factorisation not positive definite, a component without constraint, ...).
class SolverFailure : public Error {
 public:
  using Error::Error;
};

// A file could not be read or written, or its content is not a valid file of its format.
class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace hskel
