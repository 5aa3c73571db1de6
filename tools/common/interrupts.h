#pragma once
// SIGINT and SIGTERM end a tool with one line on stderr and the status a
// shell expects (128 + the signal), after removing the image file being
// written, if any: outputs are written whole or not at all
// (engine::writeImage), so an interrupted run leaves nothing behind.

namespace cli {

// `program` names the tool in the line; it must outlive the process.
void exitCleanlyOnInterrupt(const char* program);

// Another file the handler removes (a video's temporary, say) while it is
// set; "" for none. `path` must live until it is replaced.
void removeOnInterrupt(const char* path);

}  // namespace cli
