"""leo/scenarios."""
