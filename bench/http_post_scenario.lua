-- wrk script: every request POSTs one scenario file to /api/v1/simulations.
-- The file is FLEXTUNE_SCENARIO (default presets/paper-table4.json).
local path = os.getenv("FLEXTUNE_SCENARIO") or "presets/paper-table4.json"
local file = assert(io.open(path, "rb"))
wrk.method = "POST"
wrk.body = file:read("*a")
file:close()
wrk.headers["Content-Type"] = "application/json"
