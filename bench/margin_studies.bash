# The study summaries whose resolved D3 differences set the decision rule's margin
# (fdem_sweep --margin-from, the smallest at each D3): the ensembles of the study at
# settings shown equivalent (docs/speed_accuracy.md, "The decision rule"). Sourced by the
# scripts that judge a knob; ROOT is the source tree.
MARGIN_STUDIES=("$ROOT/results/study_2000/study_summary.csv" "$ROOT/results/study_2000_former/study_summary.csv")
