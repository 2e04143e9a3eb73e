# Shared by the CLI test scripts (sourced, not a test itself): the binary and
# the repository root from $1 and $2, a scratch folder removed on exit, and the
# named checks every script reports with.
PV=$1
ROOT=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() {  # check NAME CONDITION...: "ok" or "FAIL" and the name; a failure fails the script
  local name=$1; shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; fail=1; fi
}
one_error_line() {  # the stderr file $1 holds exactly one line starting "phongview: error: "
  [ "$(wc -l <"$1")" -eq 1 ] && grep -q '^phongview: error: ' "$1"
}
