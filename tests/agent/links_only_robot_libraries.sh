#!/bin/sh
# The robot build must not pull in the simulator or the learning libraries.
# Only the libraries' names are matched: ldd's load addresses are random hex, and one that
# happened to contain "c10" once failed this test.
status=0
for binary in "$@"; do
  listing=$(ldd "$binary") || { echo "ldd failed on $binary"; exit 1; }
  names=$(echo "$listing" | awk '{print $1}')
  echo "$names" | grep -q '^libtinyxml2' || { echo "$binary: no libtinyxml2"; status=1; }
  banned=$(echo "$names" | grep -Ei '^lib(mujoco|torch|c10|pagmo)') && {
    echo "$binary links $banned"; status=1; }
done
exit $status
