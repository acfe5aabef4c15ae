#!/usr/bin/env bash
# Writes, into OUT_DIR, a deb-src entry for every 'deb' entry of this machine's
# apt sources: same URIs, suites, components and options (Signed-By, ...), so
# `apt-get source` works behind whatever mirror the machine is set up with.
#   scripts/deb-src-sources.sh OUT_DIR [SOURCES_LIST SOURCES_PARTS_DIR]
# The two optional paths default to apt's own (apt-config: Dir::Etc::sourcelist
# and Dir::Etc::sourceparts). Use OUT_DIR as Dir::Etc::SourceParts.
set -euo pipefail
out=${1:?usage: deb-src-sources.sh OUT_DIR [SOURCES_LIST SOURCES_PARTS_DIR]}
if [ $# -ge 3 ]; then
  list=$2 parts=$3
else
  eval "$(apt-config shell list Dir::Etc::sourcelist/f parts Dir::Etc::sourceparts/d)"
fi
mkdir -p "$out"

# One-line format: "deb [options] URI SUITE [COMPONENT...]" -> the same with deb-src.
one_line_to_src() {
  sed -n -E 's/^[[:space:]]*deb([[:space:]])/deb-src\1/p' "$1"
}
# deb822 format: each stanza whose Types has "deb" is copied with "Types: deb-src"
# (every other field, continuation lines included, stays as it is).
deb822_to_src() {
  awk '
    function flush() { if (has_deb) printf "%s\n", stanza; stanza = ""; has_deb = 0 }
    /^[[:space:]]*$/ { flush(); next }
    tolower($0) ~ /^types:/ {
      value = substr($0, index($0, ":") + 1)
      if (value ~ /(^|[[:space:]])deb([[:space:]]|$)/) has_deb = 1
      $0 = "Types: deb-src"
    }
    { stanza = stanza $0 "\n" }
    END { flush() }
  ' "$1"
}

if [ -f "$list" ]; then
  one_line_to_src "$list" > "$out/00-sources.list"
fi
for f in "$parts"/*.list "$parts"/*.sources; do
  [ -f "$f" ] || continue
  case $f in
    *.list) one_line_to_src "$f" > "$out/$(basename "$f")" ;;
    *.sources) deb822_to_src "$f" > "$out/$(basename "$f")" ;;
  esac
done
if ! grep -qsE '^(deb-src[[:space:]]|Types: deb-src)' "$out"/*; then
  echo "deb-src-sources.sh: no 'deb' entry in $list or $parts/*.{list,sources}: nothing to derive deb-src entries from" >&2
  exit 1
fi
