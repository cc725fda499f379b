"""TRTP, target-region based trajectory prediction: lane pieces and candidate paths (``pieces``, ``paths``), the
network (``model``), batching, loss, metrics, training (``train``, ``commands``) and the ``TRTPPredictor``."""
