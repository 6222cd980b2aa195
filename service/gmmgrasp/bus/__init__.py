"""Zenoh adapter: queryables, request/result pub/sub, liveliness and table status, same schemas as HTTP."""
