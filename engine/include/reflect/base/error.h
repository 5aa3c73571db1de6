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

}  // namespace engine
