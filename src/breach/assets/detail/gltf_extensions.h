// Private to the glTF importer: the extensions it reads, decided here once. A name in extensionsUsed that is not
// read is warned as ignored; one in extensionsRequired refuses the file unless reading without it is still right.
#pragma once

#include <string>

namespace breach::gltf {

enum class ExtensionSupport {
    Read,    // the importer reads it
    Ignored, // not read, and a file that requires it still renders acceptably (warned)
    Refused, // not read: a file that requires it is refused
};

ExtensionSupport extensionSupport(const std::string& name);
// Appended to "extension <name> is not supported" where the reason is worth a line: "" or " (why)".
std::string refusalNote(const std::string& name);

} // namespace breach::gltf
