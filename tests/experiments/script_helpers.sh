# Shared by the experiment scripts (sourced, not run).

# A CMA-ES experiment that trains in seconds: 5 candidates a generation, 2 matches of 12 s
# each, the same seeds every generation and no re-evaluation, against the chaser, with every
# file it names absolute. $1: configs folder, $2:
# generations.
tiny_cmaes_experiment() {
  sed -e 's/population="8"/population="5"/' -e 's/per_evaluation="4" minutes="1"/per_evaluation="2" minutes="0.2"/' \
      -e 's/ fresh_seeds="1" reevaluate="4"//' \
      -e "s/generations=\"4\"/generations=\"$2\"/" -e "s#\.\./#$1/#g" "$1/experiments/cmaes-vs-chaser.xml"
}

# CI runs as root; Open MPI refuses that unless told (its documented variables). The shared
# memory transport only: the tests need no network.
use_local_mpi() {
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader \
         OMPI_MCA_btl_vader_single_copy_mechanism=none
}
