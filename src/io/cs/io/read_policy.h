#pragma once
// What a reader may do on the user's behalf with a file it does not trust: how much memory
// its data may take (a header that claims more is refused before anything is allocated),
// and whether the file may send it to other files outside its own folder (a glTF buffer's
// uri, an OBJ mtllib, an NRRD "data file", a .pvd member, a series' symlinks).
#include <cstddef>
#include <filesystem>
#include <string>

namespace cs::io {

// The machine's physical memory in bytes (4 GiB where the system does not say).
[[nodiscard]] std::size_t physical_memory();
// Half of the machine's physical memory (at least 256 MiB): what a read may take by default.
[[nodiscard]] std::size_t default_memory_budget();

struct ReadPolicy {
  std::size_t memory_budget = default_memory_budget();  // bytes
  bool allow_external_files = false;                    // --allow-external-files
  // Third-party readers run in this process instead of a child (io::read_isolated): for a
  // debugger, and to measure what the isolation costs (bench/isolation_benchmark). A hostile
  // file can then crash or exhaust this process.
  bool in_process = false;
  // The most seconds a third-party reader's child may take, where more than 0; else a limit
  // from the file's size (io::reading_seconds, and more for CAD parts). For tests and fuzz
  // targets, whose hostile inputs are to be refused sooner than a big file may take.
  double seconds = 0;
};

// "4G", "512M", "64k", "1.5G" or a plain number of bytes (binary units: G = 2^30). Throws
// std::invalid_argument saying what is accepted.
[[nodiscard]] std::size_t parse_memory_size(const std::string& text);
// "1.5 GiB", "300 MiB", "12 KiB", "17 bytes": for messages.
[[nodiscard]] std::string memory_size_text(std::size_t bytes);

// Throws IoError naming `file` when data of `bytes` is over the budget: "<what> needs
// 11.2 GiB, over the memory budget of 4.0 GiB (--memory-budget)".
void check_budget(const std::filesystem::path& file, const std::string& what, double bytes, const ReadPolicy& policy);

// The file that `reference` (as `file` writes it: relative to file's folder, or absolute)
// names. Unless the policy allows external files, throws IoError naming `file` and the
// reference when the reference leads out of file's folder: an absolute path elsewhere, a
// ".." escape, or a symbolic link to elsewhere. `what` says what the reference is ("buffer",
// "data file"): "model.gltf: buffer '/etc/passwd' is outside the model's folder /data (give
// --allow-external-files to read it)".
[[nodiscard]] std::filesystem::path resolve_reference(const std::filesystem::path& file, const std::string& reference,
                                                      const std::string& what, const ReadPolicy& policy);
// Whether `path` (existing or not) lies inside `folder` once both are resolved (symlinks,
// "..", "."): the test resolve_reference makes.
[[nodiscard]] bool inside_folder(const std::filesystem::path& folder, const std::filesystem::path& path);
// "it leads to /etc/hostname; " where `path` resolves elsewhere than it reads (a symbolic
// link on the way), else empty: for the messages of a refused reference.
[[nodiscard]] std::string link_note(const std::filesystem::path& path);

}  // namespace cs::io
