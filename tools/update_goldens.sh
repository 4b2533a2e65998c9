#!/usr/bin/env bash
# Prints the golden skeleton hashes of the species presets in the form tests/core/preset_test.cpp holds
# them. Run after changing generation or a preset on purpose; paste, look at the renders, commit.
set -euo pipefail
cd "$(dirname "$0")/.."
build/release/tests/seedwood_core_tests --gtest_filter=Presets.GoldenSkeletonHashes 2>&1 |
  sed -n 's/^\([a-z0-9_]*\): actual 0x\([0-9a-f]*\)$/    {"\1", 0x\2ull},/p'
