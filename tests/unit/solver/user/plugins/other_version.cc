// A library of user elements built against another version of the interface: its entry point,
// as GIMBAL_USER_ELEMENTS writes it in a header whose kApiVersion is 999, registers nothing when
// the host's version differs and reports its own (plugin_test: the ABI mismatch is refused).
extern "C" __attribute__((visibility("default"))) int gimbal_register_elements(void* registry, int host_api_version) {
  (void)registry;
  (void)host_api_version;
  return 999;
}
