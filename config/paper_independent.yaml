# F15, the independent cyclic test beyond the paper, at the paper's size: over
# config/paper_table1.yaml, in the same results folder, so that the DEM test starts from that
# run's compression branch and the model from its calibration (fit/params.yaml):
#   scripts/reproduce.sh --configfile config/paper_table1.yaml config/paper_independent.yaml
# nu_main 0.75 (not F14's 0.711), two cycles of amplitude 0.075: 0.6 of accumulated eps_dev, half
# of F14's; after a finished paper_table1 run it adds the one cyclic shear (about 20 minutes on
# this 2-core machine), its prediction and the figures.
cyclic_independent:
  nu: 0.750
  turning_points: [0.075, -0.075, 0.075, -0.075, 0.0]
figures: [F01, F03, F06, F10, F11, F12, F13, F14, F15]
