"""Writing conformance vector files (spec/conformance.md): one header line, then one vector per line."""
import json
import sys


class VectorFile:
    def __init__(self):
        self.lines = []

    def emit(self, id_, inputs, outputs=None, tol=None, error=None, note=None, limit=False):
        """A value vector (outputs, tol) or an error vector (error = the argument that must be rejected).
        An error vector is a domain error, which every implementation must reject, or with limit=True a
        resource limit of fovx's, which another implementation may set elsewhere (spec/conformance.md)."""
        vector = {"id": id_, "in": inputs}
        if note:
            vector["note"] = note
        if error is not None:
            vector["error"] = error
            vector["error_kind"] = "limit" if limit else "domain"
        else:
            vector["out"] = outputs
            vector["tol"] = tol
        self.lines.append(json.dumps(vector))

    def write(self, header):
        sys.stdout.write("\n".join([json.dumps({"header": header})] + self.lines) + "\n")
