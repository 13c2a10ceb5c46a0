"""Evaluation: plots and (later) the paper's test protocol."""
