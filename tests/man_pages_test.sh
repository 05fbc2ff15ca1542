#!/usr/bin/env bash
# The man pages the build writes (cmake/man_pages.cmake): one per command of the program's own
# table plus gaitopt(1), each rendering without a warning and holding its command's --help text.
# Usage: man_pages_test.sh GAITOPT MAN1_DIR. Exit 77 (skipped) when neither man nor groff is here.
set -euo pipefail
gaitopt="$1"
dir="$2"
if command -v man >/dev/null; then
  render() { MANWIDTH=100 man -l "$1"; }
elif command -v groff >/dev/null; then
  render() { groff -man -Tutf8 "$1"; }
else
  echo "SKIP: neither man nor groff is installed"
  exit 77
fi
fail=0
pages=0
for command in "" $("$gaitopt" --commands); do
  page="$dir/gaitopt${command:+-$command}.1"
  if [ ! -f "$page" ]; then
    echo "FAIL: $page is missing"
    fail=1
    continue
  fi
  out=$(render "$page" 2>/tmp/man_err.$$) || { echo "FAIL: $page does not render"; fail=1; }
  if [ -s /tmp/man_err.$$ ]; then
    echo "FAIL: $page: $(cat /tmp/man_err.$$)"
    fail=1
  fi
  # The page holds the help text's usage line (the first line of --help).
  help=$("$gaitopt" ${command:+$command} --help)
  usage=${help%%$'\n'*}
  if ! grep -qF -- "$(echo "$usage" | cut -c1-40)" <<<"$out"; then
    echo "FAIL: $page lacks its usage line '$usage'"
    fail=1
  fi
  pages=$((pages + 1))
done
rm -f /tmp/man_err.$$
echo "man pages: $pages checked"
exit $fail
