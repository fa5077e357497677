#!/usr/bin/env bash
# The test suite's source-tree check (the ctest tests of unit_tests/source_tree_check.cmake):
# tests write only under the build tree (unit_tests/test_paths.hpp), so a ctest run must leave
# `git status --porcelain` of the source tree as it found it.
#   snapshot  records the status before the tests; it never fails, since every test needs it
#   check     compares after the tests and fails on every entry the run added or changed (a
#             file created, modified or deleted in the source tree); with no snapshot (e.g.
#             ctest -FS) the tree must be clean
# Both skip with a message (exit 0) where git is missing or SOURCE_DIR is not a git work tree.
# usage: check_source_tree.sh snapshot|check SOURCE_DIR BUILD_DIR RECORD_FILE
set -u
mode=$1 src=$2 build=$3 record=$4
export LC_ALL=C  # one sort order for sort and comm

if ! command -v git >/dev/null 2>&1; then
  echo "git not found: source-tree check skipped"
  exit 0
fi
if ! top=$(git -C "$src" rev-parse --show-toplevel 2>&1); then
  echo "$src is not a git checkout: source-tree check skipped ($top)"
  exit 0
fi
# Only the source tree is checked, and never the build tree, even where a build folder inside
# the source tree is not ignored by .gitignore (the documented build/ is).
spec=(.)
rel_build=$(realpath --relative-to="$(realpath "$src")" "$(realpath -m "$build")")
case $rel_build in
  ..*) ;;
  .) echo "the build tree is the source tree: source-tree check skipped"; exit 0 ;;
  *) spec+=(":(exclude)$rel_build") ;;
esac
# --no-optional-locks: do not refresh the index, so this never contends with git commands run
# in the checkout meanwhile; --untracked-files=all: a new file in an untracked folder counts.
status() { git -C "$src" --no-optional-locks status --porcelain --untracked-files=all -- "${spec[@]}"; }
entries() { sed '/^$/d' | sort; }

case $mode in
  snapshot)
    if status > "$record"; then
      echo "source tree $src: $(wc -l < "$record") status entries before the tests"
    else
      echo "git status failed; the check will ask for a clean tree"
      rm -f "$record"
    fi
    exit 0
    ;;
  check)
    if ! after=$(status); then
      echo "git status failed in $src"
      exit 1
    fi
    before=""
    what="the test run changed the source tree $src"
    if [ -f "$record" ]; then
      before=$(cat "$record")
      rm -f "$record"  # a later check without a new snapshot must not use this one
    else
      what="the source tree $src is not clean (no snapshot $record to compare with)"
    fi
    added=$(comm -13 <(printf '%s\n' "$before" | entries) <(printf '%s\n' "$after" | entries))
    if [ -n "$added" ]; then
      echo "FAIL: $what; tests must write under the build tree, through test_output_path()"
      echo "(unit_tests/test_paths.hpp). New or changed git status entries:"
      printf '%s\n' "$added" | head -50 | sed 's/^/  /'
      n=$(printf '%s\n' "$added" | wc -l)
      [ "$n" -le 50 ] || echo "  ... and $((n - 50)) more"
      exit 1
    fi
    n_before=$(printf '%s\n' "$before" | entries | wc -l)
    echo "source tree $src: unchanged by the tests ($n_before entries predate the run and are not checked)"
    exit 0
    ;;
  *)
    echo "usage: $0 snapshot|check SOURCE_DIR BUILD_DIR RECORD_FILE"
    exit 2
    ;;
esac
