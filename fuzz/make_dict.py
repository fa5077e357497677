#!/usr/bin/env python3
"""Writes the libFuzzer dictionary of the deck fuzzer (fuzz/deck.dict) from the parameter
listing `pbxshock --describe` prints, so that the fuzzer knows every list name, parameter name
and choice the validator accepts, next to the XML tokens of a deck.
usage: pbxshock --describe | fuzz/make_dict.py > fuzz/deck.dict"""
import re
import sys

XML_TOKENS = [
    '<ParameterList name="', '</ParameterList>', '<ParameterList>', '<Parameter name="', '<Parameter ', '"/>', '">', '/>',
    ' type="int"', ' type="double"', ' type="string"', ' type="bool"', ' value="', ' name="', 'name="pbxshock"',
    '<?xml version="1.0"?>', '<!--', '-->', '<![CDATA[', ']]>', '&amp;', '&lt;', '&gt;', '&quot;', '&apos;', '&#10;',
]
VALUES = ['true', 'false', 'True', '0', '1', '-1', '3', '1e-300', '1e308', '-0', 'nan', 'inf', '-inf', '2147483647',
          '2147483648', '-2147483649', '4294967296', '9223372036854775808', '1e400', '0x10', '4.9e-324']


def quoted(token):
    return '"' + token.replace('\\', '\\\\').replace('"', '\\"') + '"'


def main():
    names, choices = [], []
    for line in sys.stdin:
        section = re.match(r'^\[([^\]]+)\]', line)
        if section:
            names += [n for n in section.group(1).split('/') if n not in ('deck', '<any name>')]
            continue
        param = re.match(r'^  (\S[^(]*?) \(', line)
        if param:
            names.append(param.group(1))
        allowed = re.search(r'one of: (.*)$', line)
        if allowed:
            choices += [c.strip() for c in allowed.group(1).split(',')]
    print('# libFuzzer dictionary of the deck fuzzer: XML tokens of a deck, then every list name,')
    print('# parameter name and choice of `pbxshock --describe`, then awkward numbers.')
    print('# Generated: pbxshock --describe | fuzz/make_dict.py > fuzz/deck.dict')
    seen = set()
    for kind, tokens in (('xml', XML_TOKENS), ('name', names), ('choice', choices), ('value', VALUES)):
        for t in tokens:
            token = 'name="%s"' % t if kind == 'name' else 'value="%s"' % t if kind != 'xml' else t
            if token not in seen:
                seen.add(token)
                print('%s_%d=%s' % (kind, len(seen), quoted(token)))


if __name__ == '__main__':
    main()
