// Where a command writes: the directory given with -o, else out/<name>, the name of what the command is
// about (a case's name, "figures" for the paper's figure set, a demo script's or a wing model's name)
// reduced to a safe file name. A name never makes a path: it cannot leave out/ or write anywhere else.
#pragma once

#include <filesystem>
#include <string>

namespace flapsim::app {

// `name` as one safe file name: its '/'-separated parts (with "." and ".." and empty parts dropped)
// joined by '_', every byte but ASCII letters, digits and "+-._" (NUL, spaces, '\\', UTF-8 ...) made
// '_', runs of '_' made one, leading dots dropped, at most 100 bytes. "" when nothing is left.
std::string safe_file_name(const std::string& name);

// `output` if not empty, else "out" / safe_file_name(name). Throws InputError "<source>: name: ..." when
// the name leaves nothing (give the thing a name, or -o); prints a note on stderr when the name had to
// be changed to make the directory.
std::filesystem::path output_dir(const std::filesystem::path& output, const std::string& name,
                                 const std::string& source);

// "flapsim: note: <message>" on stderr: what a command did that the user did not ask for (a renamed output
// directory, a stale staging directory removed: StagedOutput's Note).
void print_note(const std::string& message);

}  // namespace flapsim::app
