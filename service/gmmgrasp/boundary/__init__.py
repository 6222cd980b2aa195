"""What both adapters (HTTP ``api/``, Zenoh ``bus/``) share at the service boundary: RFC 9457 problems
(``problems``), Prometheus metrics (``metrics``). Nothing here imports an adapter."""
