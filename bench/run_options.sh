# Sourced by the `marops run` benchmarks (run_factor.sh, speed.sh): their common options.
# read_run_options "$@" sets runs (-n RUNS, default 5) and duration (-d DURATION_S, default 600) and options_used, the
# number of arguments the options took: the caller then does `shift "$options_used"`.
read_run_options() {
  runs=5
  duration=600
  local opt OPTIND=1
  while getopts "n:d:" opt; do
    case "$opt" in
      n) runs="$OPTARG" ;;
      d) duration="$OPTARG" ;;
      *) exit 2 ;;
    esac
  done
  options_used=$((OPTIND - 1))
}
