// {"src/...", "what the platform layer lacks"},
