#include "solver/user/library.h"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>

namespace gimbal {

namespace fs = std::filesystem;

namespace {

struct Loaded {
  std::unique_ptr<UserRegistry> registry;  // null when loading failed
  std::string error;
};

std::mutex& libraries_mutex() {
  static std::mutex m;
  return m;
}

// By canonical path: a library is opened once, and a failure is remembered with its message.
std::map<std::string, Loaded>& libraries() {
  static std::map<std::string, Loaded> loaded;
  return loaded;
}

Loaded open_library(const std::string& path) {
  Loaded out;
  dlerror();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    out.error = std::string("cannot load the library: ") + (why ? why : "unknown dlopen error");
    return out;
  }
  dlerror();
  void* symbol = dlsym(handle, GIMBAL_USER_ENTRY_POINT);
  if (!symbol) {
    out.error = "the library has no entry point '" GIMBAL_USER_ENTRY_POINT
                "' (define it with GIMBAL_USER_ELEMENTS(registry) { ... }, gimbal_user.h)";
    return out;  // the handle stays open: closing a library that ran its constructors is not worth the risk
  }
  const auto entry = reinterpret_cast<gimbal_register_elements_fn>(symbol);
  auto registry = std::make_unique<UserRegistry>(path);
  const int version = entry(registry.get(), user::kApiVersion);
  if (version != user::kApiVersion) {
    out.error = "the library was built against user-element API version " + std::to_string(version) +
                "; this Gimbal has version " + std::to_string(user::kApiVersion) +
                ": rebuild it against this Gimbal's gimbal_user.h";
    return out;
  }
  if (!registry->problems().empty()) {
    out.error = "the library's declarations are refused:";
    for (const auto& p : registry->problems()) out.error += " " + p + ";";
    out.error.pop_back();
    return out;
  }
  out.registry = std::move(registry);
  return out;
}

}  // namespace

std::string find_user_library(const std::string& name, const std::string& scene_dir,
                              std::vector<std::string>* looked_in) {
  std::vector<fs::path> candidates;
  const fs::path given(name);
  if (given.is_absolute()) {
    candidates.push_back(given);
  } else {
    candidates.push_back(fs::path(scene_dir) / given);
    if (const char* env = std::getenv("GIMBAL_PLUGIN_PATH")) {
      std::string list = env;
      size_t start = 0;
      while (start <= list.size()) {
        const size_t end = std::min(list.find(':', start), list.size());
        if (end > start) candidates.push_back(fs::path(list.substr(start, end - start)) / given);
        start = end + 1;
      }
    }
  }
  std::error_code ec;
  for (const auto& c : candidates) {
    const fs::path p = c.lexically_normal();
    if (looked_in) looked_in->push_back(p.string());
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return "";
}

// "<stem>.so" or "<stem>.so.N[.M…]" with a non-empty stem (written out by hand: std::regex trips
// GCC 12's -Wmaybe-uninitialized in the -Werror sanitizer build).
static bool is_shared_object_name(const std::string& file) {
  for (size_t at = file.rfind(".so"); at != std::string::npos && at > 0; at = file.rfind(".so", at - 1)) {
    size_t i = at + 3;
    bool ok = true;
    while (ok && i < file.size()) {  // (\.[0-9]+)*
      if (file[i] != '.' || i + 1 >= file.size() || !std::isdigit(static_cast<unsigned char>(file[i + 1]))) ok = false;
      for (++i; ok && i < file.size() && std::isdigit(static_cast<unsigned char>(file[i])); ++i) {}
    }
    if (ok) return true;
  }
  return false;
}

std::string library_name_problem(const std::string& name) {
  if (name.empty()) return "an empty name";
  if (name.size() > 4096) return "a name of " + std::to_string(name.size()) + " bytes; at most 4096";
  for (char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "a control character in the name";
  const bool shared_object = is_shared_object_name(fs::path(name).filename().string());
  if (!shared_object) return "expected a shared object (a file name ending in .so or .so.N)";
  return "";
}

std::string printable(const std::string& name) {
  std::string out;
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

const UserRegistry* load_user_library(const std::string& path, std::string* error) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::path(path), ec);
  const std::string key = ec ? path : canonical.string();
  std::lock_guard<std::mutex> lock(libraries_mutex());
  auto it = libraries().find(key);
  if (it == libraries().end()) it = libraries().emplace(key, open_library(key)).first;
  if (!it->second.registry && error) *error = it->second.error;
  return it->second.registry.get();
}

}  // namespace gimbal
