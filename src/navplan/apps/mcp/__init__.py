"""The MCP server for LLM agents (`navplan mcp`): navplan.apps.mcp.server."""
