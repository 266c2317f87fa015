// Runs `pipette dap` as the debug adapter of the `pipette` debug type. The program comes from
// the `pipette.path` setting (default: `pipette` on PATH); it runs in the workspace folder, so
// relative paths in a launch configuration mean the same as in a terminal there.
const vscode = require('vscode');

function activate(context) {
  const factory = {
    createDebugAdapterDescriptor(session) {
      const program = vscode.workspace.getConfiguration('pipette').get('path') || 'pipette';
      const folder = session.workspaceFolder;
      const options = folder ? { cwd: folder.uri.fsPath } : undefined;
      return new vscode.DebugAdapterExecutable(program, ['dap'], options);
    },
  };
  context.subscriptions.push(vscode.debug.registerDebugAdapterDescriptorFactory('pipette', factory));
}

function deactivate() {}

module.exports = { activate, deactivate };
