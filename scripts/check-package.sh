#!/usr/bin/env bash
# Builds the .deb with CPack from a release build, installs it with apt (which pulls its
# dependencies), and starts the installed editor in smoke-test mode under Xvfb, on its own and
# on the installed demo.
# Needs root (or sudo). Usage: scripts/check-package.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/ci}
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
rm -f "$build"/chaoreo_*.deb
(cd "$build" && cpack -G DEB)
deb=$(ls "$build"/chaoreo_*.deb)
echo "check-package: built $deb"
dpkg-deb --info "$deb" | sed -n '/Depends/p'
$sudo apt-get install -y -qq "./$deb"
test -x /usr/bin/chaoreo && test -x /usr/bin/chaoreo-cli
test -f /usr/share/applications/io.github.chaoreo.Chaoreo.desktop
test -f /usr/share/metainfo/io.github.chaoreo.Chaoreo.metainfo.xml
test -f /usr/share/icons/hicolor/scalable/apps/chaoreo.svg
test -f /usr/share/man/man1/chaoreo-cli.1
test -f /usr/share/mime/packages/chaoreo.xml
test -f /usr/share/chaoreo/demo/salsa-61_10-follow.bvh
test -f /usr/share/chaoreo/demo/SOURCE.md
test -f /usr/share/chaoreo/docs/user-guide.md  # Help > User Guide
test -f /usr/share/chaoreo/docs/images/editor-1366x768.png
/usr/bin/chaoreo-cli --version
QT_QPA_PLATFORM=xcb LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 1280x800x24" \
  /usr/bin/chaoreo --smoke-test
# The demo from the installed files (not the source tree's): its dance opens, trains, varies.
QT_QPA_PLATFORM=xcb LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 1280x800x24" \
  /usr/bin/chaoreo --smoke-test --demo | tee "$build/check-package-demo.txt"
grep -q "^demo: /usr/share/chaoreo/demo/salsa-61_10-follow.bvh$" "$build/check-package-demo.txt"
echo "check-package: installed package starts"
