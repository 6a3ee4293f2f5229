"""The plot dock (pyqtgraph) and the live-values hub that feeds it, the status strip and the
events dock."""
