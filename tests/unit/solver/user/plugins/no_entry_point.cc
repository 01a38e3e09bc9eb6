// A shared library that is not a library of user elements: it lacks the entry point
// gimbal_register_elements (plugin_test: "has no entry point").
extern "C" __attribute__((visibility("default"))) int not_gimbal_elements() { return 1; }
