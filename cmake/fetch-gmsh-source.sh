#!/usr/bin/env bash
# Fetches the orig tarball of Debian's source package gmsh 4.13.1+ds1 with apt's own client,
# checks its SHA-256 and prints its path.
#
#   fetch-gmsh-source.sh DESTDIR
#
# The deb-src entry is derived from the machine's own Debian apt sources (the URI of its
# Debian archive entry) with suite trixie, where 4.13.1 lives. It is written into a private apt
# configuration under DESTDIR/apt, so the machine's own apt setup is left untouched. No host name
# is written here: it comes from /etc/apt.
set -euo pipefail

dest=${1:?usage: fetch-gmsh-source.sh DESTDIR}
version=4.13.1+ds1
debrev=6
sha256=af29c7d857090db67b9236a6092587de8f73f91d611db5e28ba9b9552039e007
tarball=gmsh_${version}.orig.tar.xz

mkdir -p "$dest"
dest=$(cd "$dest" && pwd)
if [ -f "$dest/$tarball" ] && echo "$sha256  $dest/$tarball" | sha256sum -c --status; then
  echo "$dest/$tarball"
  exit 0
fi

fail() {
  cat >&2 <<MSG
quadflow: cannot get the Gmsh ${version%+*} source: $*
  Either let apt reach a Debian archive that carries trixie's sources, or point the build at a
  source you already have:  cmake -DGMSH_SOURCE=/path/to/gmsh-4.13.1-source-tree-or-tarball ...
MSG
  exit 1
}

command -v apt-get >/dev/null || fail "apt-get is not available on this machine"

# The machine's Debian archive URI, from deb822 .sources files or one-line .list files.
uri=""
for f in /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] || continue
  u=$(awk '
    /^[[:space:]]*$/ { if (deb && debian && uri != "") { print uri; exit } deb=0; debian=0; uri=""; next }
    /^Types:/ { deb = ($0 ~ /[[:space:]]deb([[:space:]]|$)/) }
    /^URIs:/ { uri = $2 }
    /^Suites:/ { debian = ($0 ~ /(bookworm|trixie|bullseye|sid|stable|testing)([[:space:]]|$)/ && $0 !~ /security/) }
    END { if (deb && debian && uri != "") print uri }' "$f" | head -n 1)
  if [ -n "$u" ]; then uri=$u; break; fi
done
if [ -z "$uri" ]; then
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    u=$(awk '$1 == "deb" && $0 !~ /security/ {
             for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:\/\//) { print $i; exit } }' "$f" |
        grep -i debian | head -n 1 || true)
    if [ -n "$u" ]; then uri=$u; break; fi
  done
fi
[ -n "$uri" ] || fail "no Debian archive entry found in /etc/apt"

apt_dir="$dest/apt"
mkdir -p "$apt_dir/lists/partial" "$apt_dir/sources.list.d" "$apt_dir/archives/partial"
cat > "$apt_dir/sources.list" <<SRC
deb-src $uri trixie main
SRC
keyring=/usr/share/keyrings/debian-archive-keyring.gpg
opts=(-o "Dir::Etc::SourceList=$apt_dir/sources.list"
      -o "Dir::Etc::SourceParts=$apt_dir/sources.list.d"
      -o "Dir::State::Lists=$apt_dir/lists"
      -o "Dir::Cache::Archives=$apt_dir/archives"
      -o "APT::Sandbox::User=root")
[ -f "$keyring" ] && opts+=(-o "Dir::Etc::TrustedParts=/usr/share/keyrings" )

echo "quadflow: fetching Debian source package gmsh=${version}-${debrev} (suite trixie) with apt-get" >&2
apt-get "${opts[@]}" -qq update >&2 || fail "apt-get update of the trixie deb-src entry failed"
( cd "$dest" && apt-get "${opts[@]}" source --download-only --tar-only "gmsh=${version}-${debrev}" >&2 ) ||
  ( cd "$dest" && apt-get "${opts[@]}" source --download-only --tar-only "gmsh=${version}" >&2 ) ||
  fail "apt-get source gmsh=${version} failed"

[ -f "$dest/$tarball" ] || fail "apt-get did not leave $tarball in $dest"
echo "$sha256  $dest/$tarball" | sha256sum -c --status ||
  fail "$tarball has the wrong SHA-256 (expected $sha256)"
echo "$dest/$tarball"
