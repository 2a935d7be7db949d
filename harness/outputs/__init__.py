"""What a run leaves behind: CSV/JSON logs, run files and the summary table, plots, the HTML report, multi-run figures."""
