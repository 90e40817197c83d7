"""The teaching interaction: dialog, Leo the agent and its cues, teachers, the session."""
