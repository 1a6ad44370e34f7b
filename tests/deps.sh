#!/bin/sh
# Install the Debian packages given as arguments when some are missing:
# directly when run as root, otherwise print the exact command and fail.
# Not Debian (a cluster's RHEL or SUSE, with its modules): nothing to check.
if ! command -v dpkg-query >/dev/null 2>&1; then
    echo "deps: no dpkg-query (not Debian): not checking packages; the build needs:$(printf ' %s' "$@")" >&2
    exit 0
fi
missing=""
for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
        missing="$missing $p"
done
[ -z "$missing" ] && exit 0
line="apt-get install -y --no-install-recommends$missing"
if [ "$(id -u)" = 0 ]; then
    echo "deps: installing:$missing"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq && $line || { echo "deps: '$line' failed" >&2; exit 1; }
else
    echo "deps: missing packages:$missing" >&2
    echo "deps: run as root:  $line" >&2
    exit 1
fi
