# tests of this area: one gimbal_add_test(...) per file
