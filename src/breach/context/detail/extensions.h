// Private to context/: extension lists as EGL and WGL return them (names separated by single spaces).
#pragma once

namespace breach::context {

// True when `name` is a whole entry of the space-separated `list` (a prefix of a longer name does not count).
bool hasExtension(const char* list, const char* name);

} // namespace breach::context
