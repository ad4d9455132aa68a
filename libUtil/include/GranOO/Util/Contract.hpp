#pragma once

#include "GranOO/Util/Error.hpp"

#include <string>

// Design-by-contract checks (thesis §2.4.1, robustness). Compiled in when GRANOO_CONTRACTS is
// defined (the CMake option of the same name, on in Debug builds), compiled out otherwise so
// the hot paths pay nothing. A violation throws Util::ContractViolation, whose message names
// the condition, the source position and the explanation.

namespace Util {

class ContractViolation : public Error {
public:
  using Error::Error;
};

[[noreturn]] void FailContract(const char* kind, const char* condition, const char* file, int line,
                               const std::string& message);

} // namespace Util

#if defined(GRANOO_CONTRACTS)
#define GRANOO_REQUIRE(cond, message)                                                    \
  do {                                                                                   \
    if (!(cond)) ::Util::FailContract("precondition", #cond, __FILE__, __LINE__, message); \
  } while (false)
#define GRANOO_ENSURE(cond, message)                                                      \
  do {                                                                                    \
    if (!(cond)) ::Util::FailContract("postcondition", #cond, __FILE__, __LINE__, message); \
  } while (false)
#else
#define GRANOO_REQUIRE(cond, message) ((void)0)
#define GRANOO_ENSURE(cond, message) ((void)0)
#endif
