#pragma once
// One error type for everything the engine reports to a user: a message that
// already says what went wrong and where.

#include <stdexcept>
#include <string>

namespace engine {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A failure of the machine rather than of the input, which the same work may
// not meet again: a lost device, device or host memory exhausted, a full
// disk. reflect-render exits with 4 for it, which a scheduler may retry.
class TransientError : public Error {
public:
    using Error::Error;
};

}  // namespace engine
