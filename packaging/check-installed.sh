#!/usr/bin/env bash
# packaging/check-installed.sh DEB: run by 'scripts/package --check' as root inside a pristine
# Debian 12 root. Installs DEB with apt-get as a user would (no recommends), then runs both
# programs from their installed paths with no source tree on the machine; screenshots go to
# /root/out when that folder exists.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
t0=$SECONDS
fail() { echo "check-installed: FAILED: $*" >&2; exit 1; }
step() { echo "check-installed: $*"; }

[ -f "${1:-}" ] || fail "usage: check-installed.sh DEB"
deb=/tmp/$(basename "$1")
cp "$1" "$deb"
chmod 0644 "$deb"
# Nothing from a checkout may be found: the programs must use what the package installed.
cd /
rm -rf /root/src/main /root/project

step "apt-get install $deb"
apt-get update -q
apt-get install -y -q --no-install-recommends "$deb"
step "installed in $((SECONDS - t0)) s: $(dpkg-query -W -f='${Package} ${Version}, ${Installed-Size} KiB' tipover-studio)"

for f in /usr/bin/tipover /usr/bin/tipover-studio \
         /usr/share/applications/tipover-studio.desktop \
         /usr/share/icons/hicolor/scalable/apps/tipover-studio.svg \
         /usr/share/metainfo/tipover-studio.metainfo.xml \
         /usr/share/man/man1/tipover.1.gz /usr/share/man/man1/tipover-studio.1.gz \
         /usr/share/tipover-studio/models/paper-wmm/paper-wmm.urdf \
         /usr/share/tipover-studio/sessions/paper-wmm-near-tipping.json \
         /usr/share/tipover-studio/resources/scenarios/teaching-braking-downhill.json \
         /usr/share/doc/tipover-studio/copyright; do
  [ -s "$f" ] || fail "the package did not install $f"
done
[ "$(command -v tipover)" = /usr/bin/tipover ] || fail "tipover is not /usr/bin/tipover"
[ "$(command -v tipover-studio)" = /usr/bin/tipover-studio ] || fail "tipover-studio is not /usr/bin/tipover-studio"

step "tipover eval --model paper-wmm --state - (state {})"
echo '{}' | tipover eval --model paper-wmm --state - >/tmp/eval.json || fail "tipover eval exited $?"
grep -q '"tom_max"' /tmp/eval.json || fail "tipover eval printed no tom_max: $(head -c 300 /tmp/eval.json)"
step "tipover eval with an installed example state"
tipover eval --model paper-wmm \
  --state /usr/share/tipover-studio/models/paper-wmm/states/slope5-uphill-pushing.json >/tmp/eval2.json ||
  fail "tipover eval (example state) exited $?"
grep -q '"status": "avoiding"' /tmp/eval2.json || fail "unexpected status: $(grep status /tmp/eval2.json)"
tipover model --model paper-wmm >/dev/null || fail "tipover model exited $?"
tipover simulate --case 3 --scheme 2 --json >/dev/null || fail "tipover simulate exited $?"

# A virtual display for the window, for this check only (not a dependency of the package).
apt-get install -y -q --no-install-recommends xvfb xauth
shot() {  # shot NAME ARGS...: tipover-studio ARGS --screenshot /tmp/NAME.png on Xvfb
  local name=$1
  shift
  step "tipover-studio $* --screenshot (xvfb-run, xcb)"
  xvfb-run -a -s "-screen 0 1600x1000x24" tipover-studio "$@" --screenshot "/tmp/$name.png" ||
    fail "tipover-studio $* exited $?"
  [ -s "/tmp/$name.png" ] || fail "tipover-studio $* wrote no /tmp/$name.png"
  [ "$(head -c 8 "/tmp/$name.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
    fail "/tmp/$name.png is not a PNG"
  step "  /tmp/$name.png: $(stat -c %s "/tmp/$name.png") bytes"
  if [ -d /root/out ]; then cp "/tmp/$name.png" /root/out/; fi
}
shot shot --model paper-wmm
shot session --session /usr/share/tipover-studio/sessions/paper-wmm-near-tipping.json
shot teaching --model paper-wmm --teaching-preset 1.0

step "apt-get remove"
apt-get remove -y -q tipover-studio >/dev/null
[ ! -e /usr/bin/tipover ] || fail "/usr/bin/tipover is still there after apt-get remove"
step "passed in $((SECONDS - t0)) s"
