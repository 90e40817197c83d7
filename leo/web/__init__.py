"""``leo serve``: a local web page where a person teaches Leo live (viser and mjviser)."""
