// A shared library without radiant's entry point: loading it must fail cleanly.
extern "C" __attribute__((visibility("default"))) int not_a_radiant_plugin() {
    return 42;
}
