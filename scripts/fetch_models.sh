#!/usr/bin/env bash
# The perception models into the cache, checked against src/vision/models.lock.yaml:
# `cargo xtask fetch-models [--no-check] [--update-lock]` (xtask/src/fetch_models.rs; --help).
cd "$(dirname "${BASH_SOURCE[0]}")/.." && exec cargo xtask fetch-models "$@"
