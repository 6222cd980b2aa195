"""HTTP adapter: the FastAPI app, routers per resource, problem+json errors, limits, health, metrics."""
