"""The committed OpenAPI 3.1 document validates, is what the server serves, and lists exactly
the routes it answers: every documented (method, path) reaches a handler, every other method on
a documented path is 405, and the route table in the binary (tests/service) equals the document."""
import json
import os

import requests
from openapi_spec_validator import validate

from conftest import GLINT_SRC

METHODS = ("get", "post", "delete", "put", "patch")


def document():
    with open(os.path.join(GLINT_SRC, "server", "openapi.json")) as f:
        return json.load(f)


def concrete(path):
    return (path.replace("{id}", "0" * 32).replace("{name}", "goes8").replace("{frame}", "0.png").replace("{file}", "survey.csv"))


def test_document_validates_and_is_served(shared_server):
    doc = document()
    validate(doc)
    assert doc["openapi"].startswith("3.1")
    assert requests.get(shared_server.url + "/v1/openapi.json").json() == doc


def test_documented_routes_exactly(shared_server):
    doc = document()
    for path, ops in doc["paths"].items():
        for m in METHODS:
            r = requests.request(m.upper(), shared_server.url + concrete(path), json={}, timeout=60)
            if m in ops:
                # Reached the route's handler: not the router's 404/405.
                assert r.status_code != 405, (m, path)
                if r.status_code == 404:
                    assert r.json()["error"]["code"] != "unknown_route", (m, path)
                assert str(r.status_code) in ops[m]["responses"], (m, path, r.status_code)
            else:
                assert r.status_code == 405, (m, path, r.status_code)
