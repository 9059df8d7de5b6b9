#!/usr/bin/env bash
# valgrind for the memory test (tests/memory/run.sh). Sourced by test.sh; installs
# it with apt only when it is absent, so running again does nothing.
if ! command -v valgrind >/dev/null 2>&1; then
    echo "setup: installing valgrind"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq -o DPkg::Lock::Timeout=600
    apt-get install -y -qq -o DPkg::Lock::Timeout=600 valgrind >/dev/null
fi
