// Drives `pipette dap` with Microsoft's DAP client (@vscode/debugadapter-testsupport's
// DebugClient), as VS Code would: launch with a breakpoint, threads, stackTrace, scopes,
// variables (compared with values computed here on the host in float32), evaluate for watch
// and hover, stepIn, stepOut, next, stepBack, a conditional breakpoint, reverseContinue, and
// continue to the end (exited, terminated); then a launch that fails with a compile error.
// Usage: node dap_session.test.mjs PATH/TO/pipette
import assert from 'node:assert/strict';
import path from 'node:path';
import test from 'node:test';
import { fileURLToPath } from 'node:url';

import testsupport from '@vscode/debugadapter-testsupport';

const { DebugClient } = testsupport;
const pipette = process.argv[2];
if (!pipette) {
  console.error('usage: node dap_session.test.mjs PATH/TO/pipette');
  process.exit(2);
}
const here = path.dirname(fileURLToPath(import.meta.url));
const shader = path.join(here, 'shaders', 'gradient.frag');
const broken = path.join(here, 'shaders', 'broken.frag');

// The pixel and what the shader computes there, in float32 as the GPU (and Pipette) do.
const width = 64, height = 32, pixel = [10, 5];
const f = Math.fround;
const fragCoord = [pixel[0] + 0.5, height - 1 - pixel[1] + 0.5];  // PNG y runs down, gl_FragCoord.y up
const uv = [f(fragCoord[0] / width), f(fragCoord[1] / height)];
const s = f(f(uv[0] * uv[0]) + 0.25);
const tint = [1, 0.5, 0.25];
const launchArgs = { fragmentShader: shader, size: [width, height], uniforms: { uTint: tint }, pixel };

// Lines of gradient.frag.
const L = { shadeEntry: 7, shadeBody: 8, call: 14, tint: 15, loopBody: 17 };

function newClient() {
  const dc = new DebugClient(pipette, 'dap', 'pipette');
  dc.defaultTimeout = 20000;  // a debug run renders the picture first; the CI machine is shared
  return dc;
}

const top = async (dc, threadId) => (await dc.stackTraceRequest({ threadId })).body.stackFrames;
const byName = (variables, name) => {
  const v = variables.find((x) => x.name === name);
  assert.ok(v, `no variable '${name}' among ${variables.map((x) => x.name).join(', ')}`);
  return v;
};
const children = async (dc, v) => (await dc.variablesRequest({ variablesReference: v.variablesReference })).body.variables;
const evaluate = async (dc, expression, frameId, context = 'watch') =>
  (await dc.evaluateRequest({ expression, frameId, context })).body;

async function stopAfter(dc, request, reason = 'step') {
  const [event] = await Promise.all([dc.waitForEvent('stopped'), request]);
  assert.equal(event.body.reason, reason);
  return event.body.threadId;
}

test('a debug session from launch to the end', async () => {
  const dc = newClient();
  await dc.start();
  try {
    const console = [];
    dc.on('output', (e) => console.push(e.body.output));

    // launch, a breakpoint on the call, hit
    await dc.hitBreakpoint(launchArgs, { path: shader, line: L.call });
    assert.ok(console.join('').includes(`gl_FragCoord = (${fragCoord[0]}, ${fragCoord[1]}, `), console.join(''));

    // threads: the quad's four lanes, one of them the pixel asked for
    const threads = (await dc.threadsRequest()).body.threads;
    assert.equal(threads.length, 4);
    const asked = threads.filter((t) => t.name.includes(`pixel ${pixel[0]}, ${pixel[1]}`));
    assert.equal(asked.length, 1, threads.map((t) => t.name).join('; '));
    const threadId = asked[0].id;

    // stackTrace: main, in the shader's file, at the breakpoint's line
    let frames = await top(dc, threadId);
    assert.equal(frames.length, 1);
    assert.equal(frames[0].name, 'main');
    assert.equal(frames[0].line, L.call);
    assert.equal(frames[0].source.path, shader);

    // scopes and variables
    const scopes = (await dc.scopesRequest({ frameId: frames[0].id })).body.scopes;
    assert.deepEqual(scopes.map((x) => x.name), ['Locals', 'Inputs', 'Uniforms', 'Outputs']);
    const scope = async (name) => (await dc.variablesRequest({ variablesReference: scopes.find((x) => x.name === name).variablesReference })).body.variables;
    const locals = await scope('Locals');
    const uvVar = byName(locals, 'uv');
    assert.equal(uvVar.type, 'vec2');
    const uvParts = await children(dc, uvVar);
    assert.deepEqual(uvParts.map((x) => x.name), ['x', 'y']);
    assert.equal(f(Number(uvParts[0].value)), uv[0]);
    assert.equal(f(Number(uvParts[1].value)), uv[1]);
    const coord = await children(dc, byName(await scope('Inputs'), 'gl_FragCoord'));
    assert.equal(Number(byName(coord, 'x').value), fragCoord[0]);
    assert.equal(Number(byName(coord, 'y').value), fragCoord[1]);
    assert.equal(byName(await scope('Uniforms'), 'uTint').value, 'vec3(1.0, 0.5, 0.25)');
    byName(await scope('Outputs'), 'fragColor');

    // evaluate: a watch expression, a hover with children, a mistake
    assert.equal(f(Number((await evaluate(dc, 'uv.x * 2.0', frames[0].id)).result)), f(uv[0] * 2));
    const hover = await evaluate(dc, 'uv', frames[0].id, 'hover');
    assert.ok(hover.variablesReference > 0);
    await assert.rejects(evaluate(dc, 'nosuchname', frames[0].id), /nosuchname/);

    // stepIn: into shade() at its definition, two frames deep, then its first line; the
    // parameter is uv.x
    await stopAfter(dc, dc.stepInRequest({ threadId }));
    frames = await top(dc, threadId);
    assert.deepEqual(frames.map((x) => x.name), ['shade', 'main']);
    assert.equal(frames[0].line, L.shadeEntry);
    assert.equal(frames[1].line, L.call);
    await stopAfter(dc, dc.stepInRequest({ threadId }));
    frames = await top(dc, threadId);
    assert.equal(frames[0].line, L.shadeBody);
    assert.equal(f(Number((await evaluate(dc, 'x', frames[0].id)).result)), uv[0]);

    // stepOut: back in main; next: the line after the call, where s holds shade's result
    await stopAfter(dc, dc.stepOutRequest({ threadId }));
    frames = await top(dc, threadId);
    assert.deepEqual(frames.map((x) => x.name), ['main']);
    while ((await top(dc, threadId))[0].line !== L.tint) await stopAfter(dc, dc.nextRequest({ threadId }));
    frames = await top(dc, threadId);
    assert.equal(f(Number((await evaluate(dc, 's', frames[0].id)).result)), s);

    // stepBack: one statement back, exactly
    await stopAfter(dc, dc.stepBackRequest({ threadId }));
    assert.equal((await top(dc, threadId))[0].line, L.call);

    // a conditional breakpoint in the loop: stops only when i == 2
    const set = await dc.setBreakpointsRequest({ source: { path: shader }, breakpoints: [{ line: L.call }, { line: L.loopBody, condition: 'i == 2' }] });
    assert.deepEqual(set.body.breakpoints.map((b) => [b.verified, b.line]), [[true, L.call], [true, L.loopBody]]);
    await stopAfter(dc, dc.continueRequest({ threadId }), 'breakpoint');
    frames = await top(dc, threadId);
    assert.equal(frames[0].line, L.loopBody);
    assert.equal((await evaluate(dc, 'i', frames[0].id)).result, '2');
    assert.equal(f(Number((await evaluate(dc, 'c.y', frames[0].id)).result)), f(f(f(tint[1] * s) + 0.125) + 0.125));

    // reverseContinue: back past the loop's other iterations to the call's breakpoint
    await stopAfter(dc, dc.reverseContinueRequest({ threadId }), 'breakpoint');
    assert.equal((await top(dc, threadId))[0].line, L.call);

    // continue to i == 2 again, then to the end: exited, then terminated
    await stopAfter(dc, dc.continueRequest({ threadId }), 'breakpoint');
    await dc.setBreakpointsRequest({ source: { path: shader }, breakpoints: [] });
    const [exited, terminated] = await Promise.all([dc.waitForEvent('exited'), dc.waitForEvent('terminated'), dc.continueRequest({ threadId })]);
    assert.equal(exited.body.exitCode, 0);
    assert.ok(terminated);
    assert.ok(console.join('').includes('The invocation returned'), console.join(''));
  } finally {
    await dc.stop();
  }
});

test('a shader that does not compile fails the launch with file:line:col', async () => {
  const dc = newClient();
  await dc.start();
  try {
    await assert.rejects(dc.launch({ fragmentShader: broken, size: [16, 16], pixel: [1, 1] }),
                         (e) => /broken\.frag:6:30: error: 'undefinedName': undeclared identifier/.test(e.message));
  } finally {
    await dc.stop();
  }
});

test('launch arguments that are wrong fail the launch with a message naming the field', async () => {
  const dc = newClient();
  await dc.start();
  try {
    await assert.rejects(dc.launch({ fragmentShader: shader, size: [64] }), /'size' must be two whole numbers/);
  } finally {
    await dc.stop();
  }
});
