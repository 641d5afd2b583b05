#!/usr/bin/perl
# The mutant table's one reader (tests/mutation/README.md), for tests/mutation/run:
#
#   mutants.pl check TABLE SRC [ID...]   every row well formed, its `find` exactly once in SRC/file,
#                                        every ID a row; prints the selected ids, one a line
#   mutants.pl field TABLE ID COLUMN     prints one cell (defect, equivalent, file, ...)
#   mutants.pl apply TABLE ID SRC        writes `replace` over the one `find` in SRC/file
#   mutants.pl csv-row FIELD...          prints FIELDs as one CSV record (mutation.csv's rows)
#   mutants.pl csv-cell FILE KEY VALUE COLUMN
#                                        prints COLUMN of the row of any CSV FILE whose KEY is VALUE
#   mutants.pl csv-count FILE            prints how many data rows FILE has
#
# The table is CSV as the project writes it (docs/tables.md): a header, RFC 4180 quoting, lines
# starting with '#' and empty lines skipped. Every problem is one line "TABLE:LINE: ..." on stderr
# and exit status 2, before anything is built. Perl core only (perl-base is Essential in Debian).
use strict;
use warnings;

my @columns = qw(id file find replace defect equivalent);

# RFC 4180 as tables/csv.hpp writes it: quoted when a field holds a comma, quote, CR or LF, or when
# a first field starts with '#' (it would read as a comment).
sub csv_row {
    my @fields = map {
        my $f = $_;
        ($f =~ /[,"\r\n]/) ? '"' . ($f =~ s/"/""/gr) . '"' : $f
    } @_;
    $fields[0] = "\"$fields[0]\"" if @fields && $fields[0] =~ /^#/;
    return join(',', @fields) . "\n";
}

sub fail { print STDERR "tests/mutation: @_\n"; exit 2; }

# Records of the table as [line, [fields]], header first.
sub records {
    my ($table) = @_;
    open(my $in, '<', $table) or fail("$table: cannot open: $!");
    local $/;
    my $text = <$in>;
    close $in;
    $text =~ s/\r\n/\n/g;
    my (@records, @fields, $field, $quoted);
    my ($line, $start) = (1, 1);
    my $at_record_start = 1;
    $field = '';
    my $i = 0;
    my $n = length $text;
    while ($i < $n) {
        my $c = substr($text, $i, 1);
        if ($at_record_start && ($c eq '#' || $c eq "\n")) {  # a comment or an empty line
            my $end = index($text, "\n", $i);
            $end = $n if $end < 0;
            $i = $end + 1;
            ++$line;
            next;
        }
        if ($at_record_start) { $start = $line; $at_record_start = 0; }
        if ($quoted) {
            if ($c eq '"') {
                if (substr($text, $i + 1, 1) eq '"') { $field .= '"'; $i += 2; next; }
                $quoted = 0;
            } else {
                ++$line if $c eq "\n";
                $field .= $c;
            }
        } elsif ($c eq '"' && $field eq '') {
            $quoted = 1;
        } elsif ($c eq ',') {
            push @fields, $field;
            $field = '';
        } elsif ($c eq "\n") {
            push @fields, $field;
            push @records, [$start, [@fields]];
            @fields = ();
            $field = '';
            $at_record_start = 1;
            ++$line;
        } else {
            $field .= $c;
        }
        ++$i;
    }
    fail("$table:$start: a quoted field is not closed") if $quoted;
    unless ($at_record_start) {  # the last record without its line end
        push @fields, $field;
        push @records, [$start, [@fields]];
    }
    return @records;
}

# The rows as hashes (with `line`), checked for shape: the header, widths, ids.
sub rows {
    my ($table) = @_;
    my @records = records($table);
    fail("$table: no header") unless @records;
    my ($header_line, $header) = @{shift @records};
    fail("$table:$header_line: header must be " . join(',', @columns)) unless "@$header" eq "@columns";
    my (@rows, %seen);
    for my $record (@records) {
        my ($line, $fields) = @$record;
        fail("$table:$line: " . scalar(@$fields) . " fields, the header has " . scalar(@columns))
            unless @$fields == @columns;
        my %row = (line => $line);
        @row{@columns} = @$fields;
        fail("$table:$line: id '$row{id}' must be letters, digits and _") unless $row{id} =~ /^[A-Za-z0-9_]+$/;
        fail("$table:$line: id '$row{id}' repeats line $seen{$row{id}}") if $seen{$row{id}};
        $seen{$row{id}} = $line;
        for my $column (qw(file find defect)) {
            fail("$table:$line: mutant '$row{id}': $column is empty") if $row{$column} eq '';
        }
        fail("$table:$line: mutant '$row{id}': replace equals find") if $row{find} eq $row{replace};
        fail("$table:$line: mutant '$row{id}': file '$row{file}' must be a relative path inside the tree")
            if $row{file} =~ m{^/|(^|/)\.\.(/|$)};
        push @rows, \%row;
    }
    fail("$table: no mutant") unless @rows;
    return @rows;
}

sub read_text {
    my ($path) = @_;
    open(my $in, '<', $path) or return undef;
    local $/;
    my $text = <$in>;
    close $in;
    return $text;
}

# Where `find` occurs in the row's file under SRC: the text and the one offset, or a failure.
sub locate {
    my ($table, $row, $src) = @_;
    my $text = read_text("$src/$row->{file}");
    fail("$table:$row->{line}: mutant '$row->{id}': cannot read $row->{file}") unless defined $text;
    my ($count, $at, $from) = (0, -1, 0);
    while ((my $k = index($text, $row->{find}, $from)) >= 0) {
        $at = $k if $count == 0;
        ++$count;
        $from = $k + 1;
    }
    fail("$table:$row->{line}: mutant '$row->{id}': find occurs $count times in $row->{file}, must be exactly once")
        unless $count == 1;
    return ($text, $at);
}

sub row_of {
    my ($table, $id, @rows) = @_;
    for my $row (@rows) { return $row if $row->{id} eq $id; }
    fail("$table: no mutant '$id'");
}

my ($command, $table, @args) = @ARGV;
if (defined $command && $command eq 'csv-row') {
    print csv_row(@ARGV[1 .. $#ARGV]);
    exit 0;
}
if (defined $command && ($command eq 'csv-cell' || $command eq 'csv-count') && defined $table) {
    my ($header_record, @records) = records($table);
    fail("$table: no header") unless $header_record;
    if ($command eq 'csv-count') { print scalar(@records), "\n"; exit 0; }
    my ($key, $value, $column) = @args;
    fail("usage: mutants.pl csv-cell FILE KEY VALUE COLUMN") unless defined $column;
    my @header = @{$header_record->[1]};
    my ($k) = grep { $header[$_] eq $key } 0 .. $#header;
    my ($c) = grep { $header[$_] eq $column } 0 .. $#header;
    fail("$table: no column '$key'") unless defined $k;
    fail("$table: no column '$column'") unless defined $c;
    for my $record (@records) {
        my $fields = $record->[1];
        if (($fields->[$k] // '') eq $value) { print $fields->[$c] // '', "\n"; exit 0; }
    }
    fail("$table: no row with $key '$value'");
}
fail("usage: mutants.pl check|field|apply TABLE ...") unless defined $table;
my @rows = rows($table);
if ($command eq 'check') {
    my ($src, @ids) = @args;
    locate($table, $_, $src) for @rows;
    my @selected = @ids ? map { row_of($table, $_, @rows) } @ids : @rows;
    print "$_->{id}\n" for @selected;
} elsif ($command eq 'field' && @args == 2) {
    my ($id, $column) = @args;
    fail("no column '$column'") unless grep { $_ eq $column } @columns;
    print row_of($table, $id, @rows)->{$column};
} elsif ($command eq 'apply' && @args == 2) {
    my ($id, $src) = @args;
    my $row = row_of($table, $id, @rows);
    my ($text, $at) = locate($table, $row, $src);
    substr($text, $at, length $row->{find}) = $row->{replace};
    my $path = "$src/$row->{file}";
    open(my $out, '>', "$path.mutant") or fail("$path.mutant: cannot write: $!");
    print $out $text or fail("$path.mutant: cannot write: $!");
    close $out or fail("$path.mutant: cannot write: $!");
    rename("$path.mutant", $path) or fail("$path: cannot replace: $!");
} else {
    fail("usage: mutants.pl check TABLE SRC [ID...] | field TABLE ID COLUMN | apply TABLE ID SRC");
}
