"""The HTTP room: `navplan serve`'s service (serve.py: the app, POST /translate and /route;
its request bodies are the request schema's, apps/request_models.py), its answers' and errors'
models (responses.py), what a body must be before the schema reads it (bodies.py), the
batches (batcher.py), a stop while requests are in flight (stopping.py), the web page's
endpoints and files (webui.py, web/), what keeps it reachable under slow and hostile clients
(guard.py: timeouts, the connection limit, the Host check, the log limit), and its worker
processes (worker.py): one checks uploaded maps (check_worker.py), one translates on big inline
maps (lane_worker.py). Imports the pipeline, apps/ and the drawings (draw/); never the CLI or
the ROS node."""
