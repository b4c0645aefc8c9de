# The convergence-in-N series (docs/fidelity.md): paper_table1's settings at a smaller N, Table 1
# only, over config/paper_table1.yaml, one run per N:
#   scripts/reproduce.sh --configfile config/paper_table1.yaml config/n_series.yaml \
#       --config particles=1000 realizations=4 name=n1000
# (2000 with 2 realizations, 4000 with 1; 9261 is the paper_table1 run itself). One thread per
# simulation: at these N two single-thread simulations side by side use two cores better than
# one on two threads (the results do not depend on the thread count).
threads: {simulation: 1, probe: 1}
figures: [F01, F03]
