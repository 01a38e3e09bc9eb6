#pragma once
// Libraries of user elements named in scenes (`library: libmy_elements.so`, docs/user_elements.md):
// found against the scene's folder, opened once per process with dlopen, their versioned entry
// point (gimbal_user.h, GIMBAL_USER_ELEMENTS) called with a registry of their own. A library is
// never closed: parsed scenes and running systems hold its elements' code.
#include <string>
#include <vector>

#include "solver/user/registry.h"

namespace gimbal {

// The file a scene's `library:` names: an absolute path as it is; a relative one against the
// scene's folder, then against each folder of the GIMBAL_PLUGIN_PATH environment variable
// (':'-separated). "" when no candidate exists; *looked_in lists the candidates tried.
std::string find_user_library(const std::string& name, const std::string& scene_dir,
                              std::vector<std::string>* looked_in);

// The registry of the library at path (loaded on first use), or null with *error saying why: the
// dynamic loader's message (dlerror), a missing entry point, an API version other than this
// Gimbal's, or declarations the registry refused. Thread-safe.
const UserRegistry* load_user_library(const std::string& path, std::string* error);

// Why a scene's `library:` value cannot name a plug-in, or "": a shared object's file name ends in
// .so or .so.N… (a scene must not make Gimbal dlopen, and run the constructors of, any file), has
// no control characters (a NUL would cut the name dlopen sees) and at most 4096 bytes.
std::string library_name_problem(const std::string& name);

// The name with control characters shown as \xNN, for messages.
std::string printable(const std::string& name);

}  // namespace gimbal
