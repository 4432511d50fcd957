#pragma once
/// @file The three error tiers of docs/style.md §5.
///   FERRO_ASSERT(cond)        debug-only internal invariant (hot loops).
///   FERRO_DEMAND(cond)        always on; a "cannot happen" state; aborts with the C++ location.
///   FERRO_THROW_UNLESS(cond, msg) API misuse; throws ferro::Error with the condition and msg.

#include <stdexcept>
#include <string>

namespace ferro {

/// Base class of every exception Ferro throws for API misuse or runtime failure.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The user's input is invalid (exit code 2). The message is already formatted for the user.
class InputError : public Error {
 public:
  using Error::Error;
};

/// A numerical failure at run time (exit code 1): no convergence, singular matrix, NaN.
class NumericalError : public Error {
 public:
  using Error::Error;
};

/// A right-hand side that cannot be evaluated at an integrator's trial state (a wheel far off its
/// rail in a rejected or Jacobian-perturbed state, say). The integrator retries with a smaller
/// step; it becomes a NumericalError, with this message, only if the retries fail too.
class RecoverableError : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

namespace internal {
[[noreturn]] void Abort(const char* condition, const char* file, int line);
[[noreturn]] void Throw(const char* condition, const std::string& message, const char* file, int line);
}  // namespace internal

}  // namespace ferro

#define FERRO_DEMAND(cond)                                            \
  do {                                                                \
    if (!(cond)) ::ferro::internal::Abort(#cond, __FILE__, __LINE__); \
  } while (0)

#ifdef NDEBUG
#define FERRO_ASSERT(cond) \
  do {                     \
  } while (0)
#else
#define FERRO_ASSERT(cond) FERRO_DEMAND(cond)
#endif

#define FERRO_THROW_UNLESS(cond, message)                                        \
  do {                                                                           \
    if (!(cond)) ::ferro::internal::Throw(#cond, (message), __FILE__, __LINE__); \
  } while (0)
