"""The TRTP network, built from swappable parts named for their role (encoders, aggregators, decoders)."""

from riskplan.prediction.trtp.model.trtp import TRTP, TRTPConfig, TRTPOutput

__all__ = ["TRTP", "TRTPConfig", "TRTPOutput"]
