// Starts `crazysim lsp` (the path from the `crazysim.path` setting) for .scn files.
// Needs `npm install` in this folder (vscode-languageclient); editors/README.md.
const vscode = require("vscode");
const { LanguageClient } = require("vscode-languageclient/node");

let client;

function activate(context) {
  const command = vscode.workspace.getConfiguration("crazysim").get("path") || "crazysim";
  const server = { command, args: ["lsp"] };
  client = new LanguageClient(
    "crazysim",
    "crazysim scenarios",
    { run: server, debug: server },
    { documentSelector: [{ scheme: "file", language: "scn" }] }
  );
  context.subscriptions.push(client);
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
