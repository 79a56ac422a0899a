"""DQN training on TorchRL, shared by every backend."""
