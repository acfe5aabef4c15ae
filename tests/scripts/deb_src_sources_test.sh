#!/usr/bin/env bash
# scripts/deb-src-sources.sh on made-up apt sources, both formats: every 'deb'
# entry gives a deb-src entry with the same URIs, suites, components and
# options; files apt ignores are ignored. And no script of scripts/ names a
# host (they must work behind any mirror).
#   deb_src_sources_test.sh REPO_ROOT WORK_DIR
set -euo pipefail
root=$1 work=$2
rm -rf "$work" && mkdir -p "$work/parts"
fail() { echo "FAIL: $*" >&2; exit 1; }

cat > "$work/sources.list" <<'SRC'
# a comment
deb [signed-by=/k/one.gpg arch=amd64] http://mirror.example/debian bookworm main contrib
deb-src http://mirror.example/debian bookworm main contrib
  deb http://other.example/debian-security bookworm-security main
SRC
cat > "$work/parts/local.sources" <<'SRC'
Types: deb
URIs: http://mirror.example/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /k/one.gpg

Types: deb-src
URIs: http://srconly.example/debian
Suites: bookworm
Components: main
SRC
cat > "$work/parts/extra.list" <<'SRC'
deb http://extra.example/x stable main
SRC
echo "deb http://ignored.example/y stable main" > "$work/parts/off.list.disabled"

"$root/scripts/deb-src-sources.sh" "$work/out" "$work/sources.list" "$work/parts"

expect_file() {  # name, expected content
  [ -f "$work/out/$1" ] || fail "no $1 written"
  diff -u <(printf '%s\n' "$2") "$work/out/$1" || fail "$1 differs"
}
expect_file 00-sources.list "deb-src [signed-by=/k/one.gpg arch=amd64] http://mirror.example/debian bookworm main contrib
deb-src http://other.example/debian-security bookworm-security main"
expect_file local.sources "Types: deb-src
URIs: http://mirror.example/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /k/one.gpg
"
expect_file extra.list "deb-src http://extra.example/x stable main"
[ ! -e "$work/out/off.list.disabled" ] || fail "a file apt ignores was converted"

# apt itself reads the result (no network: only the parse).
apt-get -o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$work/out" \
  -o "Dir::State::Lists=$work/lists" indextargets >/dev/null 2>"$work/apt.err" || {
  cat "$work/apt.err" >&2; fail "apt-get does not accept the written sources"; }

# Sources without any deb entry: a clear error, not an empty list.
mkdir -p "$work/empty"
echo "# nothing" > "$work/empty.list"
if "$root/scripts/deb-src-sources.sh" "$work/out-empty" "$work/empty.list" "$work/empty" 2>"$work/err"; then
  fail "no deb entry was accepted"
fi
grep -q "no 'deb' entry" "$work/err" || fail "unclear error: $(cat "$work/err")"

# No host name in the scripts.
if grep -rnE '[a-z]+://' "$root/scripts"; then fail "scripts/ names a host"; fi
echo "deb_src_sources_test: passed"
