"""The paper's model, derived again from first principles (numpy and scipy only)."""
