"""The paper's experiment on the closed loop: the protocol and the frequency sweep
(protocol), what is measured on a run (metrics), the verdict on its health (health) and
the plant's slam run."""
