# Sourced by the plot scripts: one argument check and one gnuplot check for all of them.
# plot_args NAME COUNT USAGE "$@": exit 2 with the usage unless there are COUNT arguments.
plot_args() {
  _name=$1 _count=$2 _usage=$3
  shift 3
  if [ $# -ne "$_count" ]; then
    echo "usage: $_name $_usage" >&2
    exit 2
  fi
}
# need_gnuplot NAME: exit 3 with one line when gnuplot is missing.
need_gnuplot() {
  if ! command -v gnuplot >/dev/null 2>&1; then
    echo "$1: gnuplot not found (scripts/install-deps.sh installs gnuplot-nox)" >&2
    exit 3
  fi
}
