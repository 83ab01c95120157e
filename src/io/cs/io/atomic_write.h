#pragma once
// Writing a file so that readers see either the old file or the whole new one: the data
// goes to a temporary file beside the target, which is then renamed over it.
#include <filesystem>
#include <functional>
#include <string>

namespace cs::io {

// Calls `write(temporary_path)`, then renames the temporary file to `target`. If `write`
// throws, the temporary file is removed and the exception propagates; `target` is untouched.
// Throws IoError if the directory does not exist or is not writable.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write);

// Writes `text` to `target` atomically; `what` names the content in an error ("preset file").
void write_text_atomically(const std::filesystem::path& target, const std::string& text, const std::string& what);

// Throws IoError if `output` is the same file as `input` (so an input is never overwritten).
void ensure_not_same_file(const std::filesystem::path& output, const std::filesystem::path& input);

}  // namespace cs::io
