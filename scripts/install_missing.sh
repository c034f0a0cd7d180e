# Sourced by scripts/setup.sh and scripts/sanitize.sh:
#   install_missing TAG PACKAGE...
# installs the Debian packages that are not installed yet (none: no apt call,
# so a set-up machine stays offline), printing "TAG: installing ...".
install_missing() {
  local tag=$1 p
  shift
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "$tag: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}
