#include "common/interrupts.h"

#include <atomic>
#include <csignal>
#include <cstring>

#include <unistd.h>

#include "reflect/image/image_io.h"

namespace cli {
namespace {

const char* programName = "";
std::atomic<const char*> alsoRemove{""};
static_assert(std::atomic<const char*>::is_always_lock_free);

// Only async-signal-safe calls: unlink, write, _exit.
void onInterrupt(int signal) {
    const char* temporary = engine::imageBeingWritten();
    if (temporary[0] != '\0') unlink(temporary);
    if (const char* other = alsoRemove.load(std::memory_order_acquire); other[0] != '\0') unlink(other);
    const char* what = signal == SIGINT ? ": interrupted (SIGINT)\n" : ": terminated (SIGTERM)\n";
    [[maybe_unused]] ssize_t written = write(STDERR_FILENO, programName, std::strlen(programName));
    written = write(STDERR_FILENO, what, std::strlen(what));
    _exit(128 + signal);
}

}  // namespace

void exitCleanlyOnInterrupt(const char* program) {
    programName = program;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

void removeOnInterrupt(const char* path) { alsoRemove.store(path, std::memory_order_release); }

}  // namespace cli
