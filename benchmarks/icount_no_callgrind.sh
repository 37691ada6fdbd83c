#!/bin/sh
# Stands in for valgrind in the ctest that proves benchmarks/icount.py --check fails when
# nothing is counted: drops the valgrind options and runs the driver natively, where the
# client requests are no-ops and no dump is written.
while [ $# -gt 0 ] && [ "${1#--}" != "$1" ]; do shift; done
exec "$@"
