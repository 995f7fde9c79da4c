#!/usr/bin/env bash
# The vision evaluation's photos into the cache: `cargo xtask fetch-test-images [--list]`
# (xtask/src/test_images.rs).
cd "$(dirname "${BASH_SOURCE[0]}")/.." && exec cargo xtask fetch-test-images "$@"
