#!/usr/bin/env bash
# What `cargo build --release --workspace` builds (sourced by setup.sh and fmu-package.sh):
# STEWART_BUILD_ARGS, empty, or with STEWART_BUILD_TESTS=1 (test.sh sets it) the test
# binaries too. `cargo test` unifies the dev-dependencies' features into the shared crates
# (fmi's into fmi-sys, libc, log...), so a build without them compiles the library and the
# FMUs with other features, and `cargo test` then compiles them again; built in one run with
# the tests, the FMUs, the packager and the tests share one build of the library.
if [ "${STEWART_BUILD_TESTS:-}" = 1 ]; then
    STEWART_BUILD_ARGS=(--lib --bins --tests)
else
    STEWART_BUILD_ARGS=()
fi
