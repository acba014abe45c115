#!/usr/bin/env bash
# Chapter 4 end to end, byte for byte: the fused maps, the validation and a fusion frame of
# the first 40 scans of meadow, written afresh by tools/fixtures/make-chapter4-goldens, must be the
# committed fixtures/goldens/chapter4/. A difference is a change of chapter 4's results: regenerate
# with that command only when it is intended, and say so in the commit.
# Usage: chapter4_goldens.sh FOVX PROJECT_ROOT WORK_DIR
set -u
fovx="$1" root="$2" work="$3"
rm -rf "$work"
"$root/tools/fixtures/make-chapter4-goldens" "$work" "$fovx" || { echo "FAIL: make-chapter4-goldens"; exit 1; }
if ! diff -r -q "$root/fixtures/goldens/chapter4" "$work"; then
  echo "FAIL: chapter 4's outputs differ from fixtures/goldens/chapter4 (above)"
  exit 1
fi
echo "ok: $(ls "$work" | wc -l) outputs of chapter 4 byte for byte as fixtures/goldens/chapter4"
