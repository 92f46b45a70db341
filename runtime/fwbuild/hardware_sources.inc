// {"src/...", "why it drives hardware"},
