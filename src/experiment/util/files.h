#pragma once
// Small file-system helpers the series need: whole-file reads and crash-safe folder copies.
#include <filesystem>
#include <string>

namespace pg::experiment {

// The whole file; empty when it cannot be read.
std::string readTextFile(const std::filesystem::path& file);

// Writes `text` to a temporary file next to `file`, syncs it and renames it over `file`.
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);

// Replaces `target` by a copy of `source` (regular files, recursively): the copy is built in
// "<target>.tmp" and renamed into place, so `target` is never a half-finished copy. A missing
// `source` gives an empty `target`.
void replaceWithCopy(const std::filesystem::path& source, const std::filesystem::path& target);

// A series folder remembers the settings it was started with (`file`, one "name value" per line):
// the first call writes them, later calls throw std::runtime_error when `settings` differ, so that
// resuming with other options cannot mix two experiments in one folder.
void checkSettingsFile(const std::filesystem::path& file, const std::string& settings);

// The first executable `name` in $PATH; empty when there is none.
std::filesystem::path findInPath(const std::string& name);

}  // namespace pg::experiment
