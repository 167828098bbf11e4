# Sourced by the scripts that build from Debian's own source packages
# (tools/build-opencv): harmonav_add_deb_src adds a deb-src entry copying the
# URIs of the Debian entry configured on the machine. Returns 0 when an entry
# was already there, 1 when it added one (apt-get update is then needed).
HARMONAV_DEB_SRC_LIST=/etc/apt/sources.list.d/harmonav-deb-src.sources

harmonav_add_deb_src() {
  [[ -f "$HARMONAV_DEB_SRC_LIST" ]] && return 0
  grep -rqs '^Types:.*deb-src' /etc/apt/sources.list.d/ && return 0
  grep -qs '^deb-src ' /etc/apt/sources.list && return 0
  local uri="" suite=""
  if [[ -f /etc/apt/sources.list.d/debian.sources ]]; then
    # deb822: the first stanza whose suite has no "-security"/"-updates"
    read -r uri suite < <(awk '/^URIs:/{u=$2} /^Suites:/{for(i=2;i<=NF;i++) if($i !~ /-/){s=$i}}
      /^$/{if(u!=""&&s!=""){print u" "s; exit} u="";s=""} END{if(u!=""&&s!="")print u" "s}' \
      /etc/apt/sources.list.d/debian.sources | head -1) || true
  fi
  if [[ -z "$uri" && -f /etc/apt/sources.list ]]; then
    read -r uri suite < <(awk '$1=="deb" && $3 !~ /-/ {for(i=2;i<=NF;i++) if($i !~ /^\[/){print $i, $(i+1); exit}}' \
      /etc/apt/sources.list) || true
  fi
  if [[ -z "$uri" ]]; then
    echo "no Debian apt entry found to copy for deb-src" >&2
    exit 1
  fi
  echo "adding deb-src entry $uri $suite" >&2
  ${SUDO:-} tee "$HARMONAV_DEB_SRC_LIST" >/dev/null <<SRC
Types: deb-src
URIs: $uri
Suites: $suite
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  return 1
}
