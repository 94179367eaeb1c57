#!/usr/bin/env bash
# Install the Debian packages given that are not installed yet (apt, as root or through sudo).
#   pipeline/install_packages.sh LABEL PACKAGE...
# LABEL names the caller in the one line said before installing.
set -euo pipefail
label="$1"
shift
missing=()
for package in "$@"; do
    status=$(dpkg-query -W -f='${db:Status-Status}' "$package" 2>/dev/null || true)
    [[ "$status" == installed ]] || missing+=("$package")
done
if ((${#missing[@]})); then
    echo "$label: installing ${missing[*]}" >&2
    sudo=""
    [[ $(id -u) -eq 0 ]] || sudo="sudo"
    $sudo apt-get update
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y "${missing[@]}"
fi
